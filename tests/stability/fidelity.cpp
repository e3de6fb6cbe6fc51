#include "fidelity.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "pipeline/bake.h"
#include "render/render.h"
#include "support/render_request.h"

namespace sbst {

sb::Scene scaled(const sb::Scene& scene, double k) {
  sb::Scene s = scene;
  auto view = [k](sb::CameraView& v) {
    v.position *= k;
    v.target *= k;
  };
  view(s.camera);
  for (auto& v : s.views) view(v);
  for (auto& l : s.lights) l.position *= k;
  for (auto& m : s.materials) {
    if (m.glow) m.glow->extent *= k;
  }
  for (auto& o : s.objects) {
    o.centre *= k;
    o.radius *= k;
    o.point *= k;
    o.uv_scale /= k;  // texture coordinates per length: the same texture on the same plane
    for (auto& v : o.vertices) v *= k;
    o.size *= k;
    o.major_radius *= k;
    o.minor_radius *= k;
    o.motion.base *= k;
    o.motion.u *= k;
    o.motion.v *= k;
  }
  s.origin *= k;
  return s;
}

sb::Scene load_scene_file(const std::string& path) {
  sb::Diagnostics diags;
  auto scene = sb::load_scene(path, diags);
  EXPECT_TRUE(scene) << sb::format_diagnostics(diags);
  return scene ? *scene : sb::Scene{};
}

sb::Scene load_shipped(const std::string& name) {
  return load_scene_file(std::string(SB_SOURCE_DIR) + "/variants/" + name + ".json");
}

sb::Scene load_stiff(const std::string& name) {
  return load_scene_file(std::string(SB_SOURCE_DIR) + "/tests/data/stiff/" + name + ".json");
}

sb::Image render_baked(const sb::Scene& scene, const sb::BakedShader& baked,
                       const sb::CameraView& view, int w, int h, double time, int frames,
                       double* frame_ms) {
  sb::RenderRequest r = sb_test::render_request(scene, baked, w, h, view);
  r.time = time;
  r.frames = frames;
  sb::Diagnostics diags;
  auto result = sb::render_osmesa(r, diags);
  EXPECT_TRUE(result) << sb::format_diagnostics(diags);
  if (!result)
    return sb::Image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  if (frame_ms) *frame_ms = result->frame_ms;
  return result->image;
}

sb::Image render_master(const sb::Scene& scene, int w, int h, double time) {
  const std::filesystem::path shaders = std::filesystem::path(SB_SOURCE_DIR) / "shaders_src";
  sb::Diagnostics diags;
  auto baked = sb::bake_scene(scene, sb::BakeOptions{shaders}, diags);
  EXPECT_TRUE(baked) << sb::format_diagnostics(diags);
  if (!baked)
    return sb::Image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  return render_baked(scene, *baked, scene.camera, w, h, time);
}

sb::Image render_float64(const sb::Scene& scene, int w, int h, double time) {
  sb::ReferenceRequest req;
  req.scene = &scene;
  req.view = scene.camera;
  req.width = w;
  req.height = h;
  req.time = time;
  sb::Diagnostics diags;
  auto ref = sb::render_reference(req, diags);
  EXPECT_TRUE(ref) << sb::format_diagnostics(diags);
  if (!ref) return sb::Image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  return ref->image;
}

sb::ImageDiff diff2(const sb::Image& a, const sb::Image& b) {
  std::string error;
  auto d = sb::compare_images(a, b, 2, &error);
  EXPECT_TRUE(d) << error;
  return d ? *d : sb::ImageDiff{};
}

}  // namespace sbst
