#include "pipeline/optimize.h"

#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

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

}  // namespace

std::vector<std::string> optimizer_passes(Target target, OptLevel level) {
  std::vector<std::string> passes;
  // Without dynamic indexing (GLSL ES 1.00) inlining and unrolling run even without
  // optimisation: they are what make the trace stack's indices constant there.
  bool unroll = !target_info(target).dynamic_indexing;
  if (level == OptLevel::None && !unroll) return passes;
  append(passes, kToSsa);
  if (unroll) append(passes, kUnroll);
  if (level == OptLevel::None) return passes;
  append(passes, kFold);
  if (level == OptLevel::Speed) append(passes, kSpeed);
  return passes;
}

std::optional<SpirvModule> optimize_spirv(const SpirvModule& module, Target target, OptLevel level,
                                          Diagnostics& diags) {
  std::vector<std::string> passes = optimizer_passes(target, level);
  if (passes.empty()) return module;
  spvtools::Optimizer optimizer(SPV_ENV_UNIVERSAL_1_0);
  bool failed = false;
  optimizer.SetMessageConsumer(
      [&](spv_message_level_t severity, const char*, const spv_position_t&, const char* message) {
        if (severity <= SPV_MSG_ERROR) {
          diags.error({}, std::string("spirv-opt: ") + message);
          failed = true;
        }
      });
  if (!optimizer.RegisterPassesFromFlags(passes)) {
    diags.error({}, "spirv-opt: a pass flag was not recognised");
    return std::nullopt;
  }
  SpirvModule out;
  spvtools::OptimizerOptions options;
  options.set_run_validator(false);
  if (!optimizer.Run(module.words.data(), module.words.size(), &out.words, options) || failed) {
    diags.error({}, "spirv-opt failed");
    return std::nullopt;
  }
  return out;
}

std::string disassemble_spirv(const SpirvModule& module) {
  spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_0);
  std::string text;
  tools.Disassemble(module.words, &text, SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES);
  return text;
}

}  // namespace sb
