// A scene baked from the source tree's master, drawn by the shader on OSMesa and by the float64
// reference, both at the scene's camera in a SIZE x SIZE image: the pair the analytic render
// tests read a pixel from.
#ifndef SHADERBAKE_TESTS_SUPPORT_RENDER_PAIR_H_
#define SHADERBAKE_TESTS_SUPPORT_RENDER_PAIR_H_

#include <optional>
#include <string>

#include "pipeline/bake.h"
#include "reference/reference.h"
#include "render/render.h"
#include "scene/scene.h"
#include "support/render_request.h"

namespace sb_test {

struct RenderPair {
  sb::Image gpu;  // the baked shader on OSMesa
  sb::Image cpu;  // the float64 reference
};

// Empty, with the reason in diags, when the bake or either render fails.
inline std::optional<RenderPair> render_pair(const sb::Scene& scene, int size,
                                             sb::Diagnostics& diags) {
  auto baked =
      sb::bake_scene(scene, sb::BakeOptions{std::string(SB_SOURCE_DIR) + "/shaders_src"}, diags);
  if (!baked) return std::nullopt;
  auto gpu = sb::render_osmesa(render_request(scene, *baked, size, size, scene.camera), diags);
  if (!gpu) return std::nullopt;
  sb::ReferenceRequest ref;
  ref.scene = &scene;
  ref.view = scene.camera;
  ref.width = ref.height = size;
  auto cpu = sb::render_reference(ref, diags);
  if (!cpu) return std::nullopt;
  return RenderPair{gpu->image, cpu->image};
}

}  // namespace sb_test

#endif  // SHADERBAKE_TESTS_SUPPORT_RENDER_PAIR_H_
