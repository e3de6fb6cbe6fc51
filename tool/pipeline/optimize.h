// Stage: the SPIRV-Tools optimiser, with the pass list as one explicit recipe.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "pipeline/spirv_compile.h"
#include "pipeline/target.h"

namespace sb {

// The spirv-opt flags run for a target and level, in order: none at `none`.
std::vector<std::string> optimizer_passes(Target target, OptLevel level);

// Whether the loops the master marks SB_UNROLL are unrolled: where the target cannot index
// local arrays dynamically and the level's passes rewrite loops (TargetInfo::dynamic_indexing).
bool unrolls_loops(Target target, OptLevel level);

// Runs each distinct (module, pass list) once per process: a repeat, also one in flight on
// another thread, gets the first run's result (the few most recent are kept).
std::optional<SpirvModule> optimize_spirv(const SpirvModule& module, Target target, OptLevel level,
                                          Diagnostics& diags);

// Drops the kept results, so that the next call runs the optimiser: for benchmarks that time it.
void forget_optimizer_results();

// The exactness guard around the optimiser: every float arithmetic result marked NoContraction,
// and those marks removed again (module words in, module words out).
std::vector<std::uint32_t> mark_float_arithmetic_exact(const std::vector<std::uint32_t>& words);
std::vector<std::uint32_t> strip_no_contraction(const std::vector<std::uint32_t>& words);

std::string disassemble_spirv(const SpirvModule& module);

}  // namespace sb
