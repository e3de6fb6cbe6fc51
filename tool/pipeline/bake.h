// Baking: the scene's objects, materials, lights and pinned settings become GLSL constants
// in the master shader, and every part the scene does not use is left out.
#pragma once

#include <filesystem>
#include <optional>

#include "core/diagnostics.h"
#include "pipeline/baked.h"
#include "scene/scene.h"

namespace sb {

std::filesystem::path default_shader_dir();

std::optional<BakedShader> bake_scene(const Scene& scene, const BakeOptions& options,
                                      Diagnostics& diags);

}  // namespace sb
