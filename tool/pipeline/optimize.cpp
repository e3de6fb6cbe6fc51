#include "pipeline/optimize.h"

#include <algorithm>
#include <cstdint>
#include <future>
#include <list>
#include <mutex>
#include <set>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>
#include <spirv_cross/spirv.hpp>

namespace sb {
namespace {

// Lowering to SSA form: every later pass (folding, unrolling, scalar replacement) works on
// SSA values rather than loads and stores.
const std::vector<std::string> kToSsa = {
    // Early returns become one exit, so that every function can be inlined.
    "--merge-return",
    // The tracer is one program: inlining exposes the baked constants to every use.
    "--inline-entry-points-exhaustive",
    "--eliminate-dead-functions",
    "--private-to-local",
    // Structs and arrays of locals become separate scalars where every index is constant.
    "--scalar-replacement=0",
    "--eliminate-local-single-block",
    "--eliminate-local-single-store",
    // Also called local-multi-store elimination. sokol-shdc leaves it out for WebGL because it
    // makes SPIRV-Cross emit `for (;;)` with loop-carried phis; we keep it, since it is what
    // lets the unroller and folder work, and make the loops canonical in the ES 1.00 fix-up.
    "--ssa-rewrite",
};

// Full unrolling of the loops marked [[unroll]], for targets without dynamic indexing of local
// arrays (GLSL ES 1.00: the trace stack's select loops): afterwards the stack is indexed by
// constants and scalar replacement turns it into scalars. Scene tables are not unrolled there:
// without constant arrays the baker writes them as accessor functions (bake.h, table_functions).
const std::vector<std::string> kUnroll = {
    "--loop-unroll",
    "--ccp",
    "--simplify-instructions",
    // Constant-indexed stacks and tables left by the unroller become scalars.
    "--scalar-replacement=0",
    "--ssa-rewrite",
    "--eliminate-dead-branches",
    "--eliminate-dead-code-aggressive",
    // A second round: a loop whose inner loops were unrolled (the lights loop around the
    // shadow loops) is only unrollable once their remains are cleaned up.
    "--loop-unroll",
    "--ccp",
    "--simplify-instructions",
    "--scalar-replacement=0",
    "--ssa-rewrite",
};

// Folding and dead code: what makes the baked source small and fast to compile.
const std::vector<std::string> kFold = {
    // Conditional constant propagation folds the pinned settings' branches.
    "--ccp",
    "--eliminate-dead-branches",
    "--simplify-instructions",
    "--copy-propagate-arrays",
    "--redundancy-elimination",
    "--eliminate-dead-inserts",
    "--vector-dce",
    "--eliminate-dead-code-aggressive",
    // Block merging leaves fewer, larger blocks; it is safe here because the ES 1.00 fix-up
    // rewrites the `for (;;)` it produces (the reason sokol-shdc drops it).
    "--merge-blocks",
    "--eliminate-dead-branches",
    "--eliminate-dead-code-aggressive",
};

// Only for speed: turns small branches into selects and reassociates arithmetic.
const std::vector<std::string> kSpeed = {
    "--if-conversion",
    "--reduce-load-size",
    "--simplify-instructions",
    "--redundancy-elimination",
    "--eliminate-dead-code-aggressive",
};

// Left out on purpose:
//  --loop-unroll-partial, --loop-peeling: grow code for llvmpipe and browsers alike.
//  --strength-reduction: turns multiplications into shifts that GLSL ES 1.00 lacks.
//  --convert-relaxed-to-half, --relax-float-ops: precision is the host's choice.
//  --freeze-spec-const / --set-spec-const-default-value: the scene is baked as source
//    constants, which the preprocessor prunes before glslang sees them.

void append(std::vector<std::string>& out, const std::vector<std::string>& passes) {
  out.insert(out.end(), passes.begin(), passes.end());
}

// Instructions of the module's first sections: capabilities, extensions, the memory model,
// entry points, debug names and annotations. The types and everything after follow them.
bool is_preamble(std::uint32_t op) {
  static const std::set<std::uint32_t> kPreamble = {spv::OpSourceContinued,
                                                    spv::OpSource,
                                                    spv::OpSourceExtension,
                                                    spv::OpName,
                                                    spv::OpMemberName,
                                                    spv::OpString,
                                                    spv::OpExtension,
                                                    spv::OpExtInstImport,
                                                    spv::OpMemoryModel,
                                                    spv::OpEntryPoint,
                                                    spv::OpExecutionMode,
                                                    spv::OpCapability,
                                                    spv::OpDecorate,
                                                    spv::OpMemberDecorate,
                                                    spv::OpDecorationGroup,
                                                    spv::OpGroupDecorate,
                                                    spv::OpGroupMemberDecorate,
                                                    spv::OpModuleProcessed,
                                                    spv::OpDecorateId};
  return kPreamble.count(op) != 0;
}

// Float arithmetic whose result the optimiser's folding rules may reassociate or merge:
// (x * c1) * c2 -> x * (c1 * c2), x + c1 - c2 -> x + (c1 - c2), -(-x), a / c -> a * (1 / c).
// Each of these rounds differently from the source's order, so the optimised variant would
// stop rendering bit-identically to the raw master (it did on a tilted torus seen through
// glass). OpFNegate .. OpDot: the float arithmetic opcodes, in one range.
bool is_float_arithmetic(std::uint32_t op) {
  return op >= 127 && op <= 148;
}

struct Instruction {
  std::size_t at;  // word index
  std::uint32_t opcode, count;
};

std::vector<Instruction> instructions(const std::vector<std::uint32_t>& words) {
  std::vector<Instruction> out;
  for (std::size_t i = 5; i < words.size();) {
    std::uint32_t count = words[i] >> 16;
    if (count == 0 || i + count > words.size()) break;
    out.push_back({i, words[i] & 0xffffu, count});
    i += count;
  }
  return out;
}

}  // namespace

std::vector<std::uint32_t> mark_float_arithmetic_exact(const std::vector<std::uint32_t>& words) {
  std::vector<Instruction> insts = instructions(words);
  std::set<std::uint32_t> float_types;
  std::vector<std::uint32_t> results;
  std::size_t types_start = words.size();
  for (const Instruction& in : insts) {
    const std::uint32_t* w = &words[in.at];
    if (types_start == words.size() && !is_preamble(in.opcode)) types_start = in.at;
    if (in.opcode == spv::OpTypeFloat && in.count >= 3) float_types.insert(w[1]);
    if ((in.opcode == spv::OpTypeVector || in.opcode == spv::OpTypeMatrix) && in.count >= 4 &&
        float_types.count(w[2])) {
      float_types.insert(w[1]);
    }
    if (is_float_arithmetic(in.opcode) && in.count >= 3 && float_types.count(w[1])) {
      results.push_back(w[2]);
    }
  }
  std::vector<std::uint32_t> out(words.begin(), words.begin() + types_start);
  for (std::uint32_t id : results) {
    out.insert(out.end(), {(3u << 16) | spv::OpDecorate, id, spv::DecorationNoContraction});
  }
  out.insert(out.end(), words.begin() + types_start, words.end());
  return out;
}

std::vector<std::uint32_t> strip_no_contraction(const std::vector<std::uint32_t>& words) {
  std::vector<std::uint32_t> out(words.begin(),
                                 words.begin() + std::min<std::size_t>(5, words.size()));
  for (const Instruction& in : instructions(words)) {
    bool no_contraction = in.opcode == spv::OpDecorate && in.count == 3 &&
                          words[in.at + 2] == spv::DecorationNoContraction;
    if (!no_contraction)
      out.insert(out.end(), words.begin() + in.at, words.begin() + in.at + in.count);
  }
  return out;
}

bool unrolls_loops(Target target, OptLevel level) {
  return !target_info(target).dynamic_indexing && level != OptLevel::None;
}

std::vector<std::string> optimizer_passes(Target target, OptLevel level) {
  std::vector<std::string> passes;
  // SPIRV-Cross then writes the master's functions and loops back as they were; GLSL ES 1.00's
  // loop-indexed stack stays legal (a loop index is a constant-index-expression).
  if (level == OptLevel::None) return passes;
  append(passes, kToSsa);
  // Without dynamic indexing (GLSL ES 1.00) the SSA form's loops could not be made canonical
  // again: unrolling makes the trace stack's indices constant instead.
  if (unrolls_loops(target, level)) append(passes, kUnroll);
  append(passes, kFold);
  if (level == OptLevel::Speed) append(passes, kSpeed);
  return passes;
}

namespace {

// One optimiser run: the module's words, or nothing and spirv-opt's errors.
struct OptimizerRun {
  std::optional<std::vector<std::uint32_t>> words;
  std::vector<std::string> errors;
};

OptimizerRun run_optimizer(const std::vector<std::uint32_t>& words,
                           const std::vector<std::string>& passes) {
  OptimizerRun run;
  spvtools::Optimizer optimizer(SPV_ENV_UNIVERSAL_1_0);
  optimizer.SetMessageConsumer(
      [&](spv_message_level_t severity, const char*, const spv_position_t&, const char* message) {
        if (severity <= SPV_MSG_ERROR) run.errors.push_back(std::string("spirv-opt: ") + message);
      });
  if (!optimizer.RegisterPassesFromFlags(passes)) {
    run.errors.push_back("spirv-opt: a pass flag was not recognised");
    return run;
  }
  spvtools::OptimizerOptions options;
  options.set_run_validator(false);
  // Folding stays exact: float arithmetic is marked NoContraction while the passes run (the
  // folding rules leave such instructions in the source's order), and the marks are removed
  // again before SPIRV-Cross, which would otherwise print `precise` or extra temporaries. The
  // master uses no `precise` of its own, so every NoContraction in the result is ours.
  std::vector<std::uint32_t> marked = mark_float_arithmetic_exact(words);
  std::vector<std::uint32_t> out;
  if (!optimizer.Run(marked.data(), marked.size(), &out, options) || !run.errors.empty()) {
    run.errors.push_back("spirv-opt failed");
    return run;
  }
  run.words = strip_no_contraction(out);
  return run;
}

// The optimiser is deterministic, and the variants of one scene for targets that bake alike
// (glsl120, glsl330 and glsl300es bake the same text) reach it with the same module and pass
// list: a build runs each distinct pair once (the report and pipeline_bench forget the results
// before each compile, to time spirv-opt itself). A second thread asking for a pair in flight
// waits for the first's result instead of repeating it. Keyed by the words and passes
// themselves (no hash to collide); the few most recent pairs are kept.
class OptimizerMemo {
 public:
  std::shared_future<OptimizerRun> get(const std::vector<std::uint32_t>& words,
                                       const std::vector<std::string>& passes) {
    std::string key(reinterpret_cast<const char*>(words.data()), words.size() * sizeof words[0]);
    for (const std::string& pass : passes) key += '\0' + pass;
    std::promise<OptimizerRun> promise;
    std::shared_future<OptimizerRun> future = promise.get_future().share();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto it = entries_.begin(); it != entries_.end(); ++it) {
        if (it->first != key) continue;
        entries_.splice(entries_.begin(), entries_, it);  // most recent first
        return entries_.front().second;
      }
      entries_.emplace_front(std::move(key), future);
      if (entries_.size() > kEntries) entries_.pop_back();
    }
    promise.set_value(run_optimizer(words, passes));
    return future;
  }

  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.clear();  // requests in flight keep their futures
  }

 private:
  static constexpr std::size_t kEntries = 8;
  std::mutex mutex_;
  std::list<std::pair<std::string, std::shared_future<OptimizerRun>>> entries_;
};

OptimizerMemo& optimizer_memo() {
  static OptimizerMemo memo;
  return memo;
}

}  // namespace

std::optional<SpirvModule> optimize_spirv(const SpirvModule& module, Target target, OptLevel level,
                                          Diagnostics& diags) {
  std::vector<std::string> passes = optimizer_passes(target, level);
  if (passes.empty()) return module;
  OptimizerRun run = optimizer_memo().get(module.words, passes).get();  // a copy: the entry may go
  for (const std::string& error : run.errors) diags.error({}, error);
  if (!run.words) return std::nullopt;
  SpirvModule out;
  out.words = std::move(*run.words);
  return out;
}

void forget_optimizer_results() {
  optimizer_memo().clear();
}

std::string disassemble_spirv(const SpirvModule& module) {
  spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_0);
  std::string text;
  tools.Disassemble(module.words, &text, SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES);
  return text;
}

}  // namespace sb
