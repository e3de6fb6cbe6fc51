// Stage: SPIR-V -> target GLSL (SPIRV-Cross).
#pragma once

#include <optional>
#include <string>

#include "diagnostics.h"
#include "spirv_compile.h"
#include "target.h"

namespace sb {

std::optional<std::string> emit_glsl(const SpirvModule& module, Target target, Stage stage,
                                     Diagnostics& diags);

}  // namespace sb
