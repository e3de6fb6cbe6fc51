// Stage: baked GLSL 4.50 -> SPIR-V with OpenGL semantics (glslang).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/diagnostics.h"
#include "pipeline/preprocess.h"
#include "pipeline/target.h"

namespace sb {

struct SpirvModule {
  std::vector<std::uint32_t> words;
};

struct SpirvCompileOptions {
  // Marks the scene loops [[unroll]] (GL_EXT_control_flow_attributes), for targets whose
  // rules forbid indexing constant tables by a loop (GLSL ES 1.00).
  bool unroll_scene_loops = false;
};

std::optional<SpirvModule> compile_to_spirv(const SourceText& source, Stage stage,
                                            const SpirvCompileOptions& options, Diagnostics& diags);

// Once per process, before any thread compiles (glslang keeps global tables).
void initialize_glslang();

}  // namespace sb
