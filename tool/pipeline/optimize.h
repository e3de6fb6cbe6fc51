// Stage: the SPIRV-Tools optimiser, with the pass list as one explicit recipe.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "pipeline/spirv_compile.h"
#include "pipeline/target.h"

namespace sb {

// The spirv-opt flags run for a target and level, in order.
std::vector<std::string> optimizer_passes(Target target, OptLevel level);

std::optional<SpirvModule> optimize_spirv(const SpirvModule& module, Target target, OptLevel level,
                                          Diagnostics& diags);

std::string disassemble_spirv(const SpirvModule& module);

}  // namespace sb
