// Stage: SPIR-V -> target GLSL (SPIRV-Cross).
#pragma once

#include <optional>
#include <string>

#include "core/diagnostics.h"
#include "pipeline/spirv_compile.h"
#include "pipeline/target.h"

namespace sb {

std::optional<std::string> emit_glsl(const SpirvModule& module, Target target, Diagnostics& diags);

}  // namespace sb
