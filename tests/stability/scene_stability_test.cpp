// The stability suite, whole renders: the scene offset far from the origin, glsl100es at
// mediump against highp, and (with SB_STABILITY_BENCH=1, from bench/stability.sh) the frame
// time the robust intersections cost against the thesis's formulas.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "fidelity.h"
#include "pipeline/bake.h"
#include "pipeline/pipeline.h"
#include "pipeline/preprocess.h"
#include "probe.h"
#include "reference/reference.h"
#include "render/render.h"
#include "scene/scene.h"
#include "support/render_request.h"
#include "support/temp_dir.h"

namespace sbst {
namespace {

using glm::dvec3;

const std::filesystem::path kShaderDir = std::filesystem::path(SB_SOURCE_DIR) / "shaders_src";

// The baked master with intersect.glsl's lines replaced by intersect_thesis.glsl's (same
// functions, same feature flags): the thesis baseline of a real render.
sb::BakedShader with_formulas(sb::BakedShader baked, Formulas f) {
  if (f == Formulas::Robust) return baked;
  sb::Diagnostics diags;
  auto thesis = sb::preprocess(
      kShaderDir / "intersect_thesis.glsl", baked.features.flags(),
      [](const std::string&) { return std::nullopt; }, diags);
  EXPECT_TRUE(thesis) << sb::format_diagnostics(diags);
  if (!thesis) return baked;
  auto& lines = baked.fragment.lines;
  auto from_intersect = [](const sb::SourceLine& l) {
    return std::filesystem::path(l.origin.file).filename() == "intersect.glsl";
  };
  auto first = std::find_if(lines.begin(), lines.end(), from_intersect);
  auto last = std::find_if(lines.rbegin(), lines.rend(), from_intersect).base();
  EXPECT_TRUE(first != lines.end()) << "no intersect.glsl lines in the baked master";
  if (first == lines.end()) return baked;
  auto at = lines.erase(first, last);
  lines.insert(at, thesis->lines.begin(), thesis->lines.end());
  return baked;
}

sb::BakedShader bake(const sb::Scene& scene) {
  sb::Diagnostics diags;
  auto baked = sb::bake_scene(scene, sb::BakeOptions{kShaderDir}, diags);
  EXPECT_TRUE(baked) << sb::format_diagnostics(diags);
  return baked ? *baked : sb::BakedShader{};
}

// The scene with every coordinate as written in its file larger by `offset`, as if it had been
// modelled there; then measured either from the world origin ("origin": "world") or from its
// default camera (the loader's default, "origin": "camera").
sb::Scene moved(const sb::Scene& base, const dvec3& offset, bool camera_relative) {
  sb::Scene s = base;
  sb::set_origin(s, dvec3(0.0));
  sb::set_origin(s, -offset);
  if (camera_relative) sb::set_origin(s, s.origin + s.camera.position);
  return s;
}

TEST(StabilityScene, WholeSceneOffset) {
  const int w = 80, h = 60;
  sb::Scene base = load_shipped("lite");
  for (bool camera_relative : {false, true}) {
    std::map<Formulas, sb::Image> at_zero;
    sb::Scene zero = moved(base, dvec3(0.0), camera_relative);
    for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
      at_zero[f] = render_baked(zero, with_formulas(bake(zero), f), *zero.find_view("front"), w, h);
    }
    // (Camera-relative, two offsets are enough: the baked coordinates do not depend on it.)
    for (double offset : camera_relative ? std::vector<double>{1e3, 1e5}
                                         : std::vector<double>{1e2, 1e3, 1e4, 1e5}) {
      sb::Scene s = moved(base, dvec3(1.0, 0.25, -0.5) * offset, camera_relative);
      sb::ImageDiff d[2];
      for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
        sb::Image img = render_baked(s, with_formulas(bake(s), f), *s.find_view("front"), w, h);
        std::string error;
        auto diff = sb::compare_images(at_zero[f], img, 1, &error);
        ASSERT_TRUE(diff) << error;
        d[f == Formulas::Robust] = *diff;
        if (std::getenv("SB_STABILITY_IMAGES")) {
          sb::write_png_atomic(std::string("/tmp/offset-") + formulas_name(f) +
                                   (camera_relative ? "-camera-" : "-world-") +
                                   std::to_string(static_cast<long>(offset)) + ".png",
                               img, nullptr);
        }
      }
      std::string name =
          "lite offset " + std::to_string(static_cast<long>(offset)) +
          (camera_relative ? ", camera-relative origin (default)" : ", world coordinates");
      // Camera-relative, the baked coordinates are the offset-0 ones (the subtraction is done
      // in double), so the image must hold at every offset. In world coordinates float32's
      // spacing at 1e2 is 2^-17 (8e-6) and the image must hold; beyond, the table says how it
      // degrades (the scene's 0.4-unit moon is a few float32 steps wide at 1e5).
      bool asserted = camera_relative || offset <= 1e2;
      // The thesis's formulas move with the scene as the robust ones do (both lose the same
      // float32 spacing in world coordinates): no claim that one fails where the other holds.
      if (asserted) {
        check_row(name, "PSNR vs offset 0 (dB)", d[0].psnr, d[1].psnr, at_least(40.0),
                  Thesis::Passes);
        check_row(name, "share of pixels > 1/255 vs offset 0", d[0].share_over, d[1].share_over,
                  at_most(0.01), Thesis::Passes);
      } else {
        print_row(name, "PSNR vs offset 0 (dB)", d[0].psnr, d[1].psnr, "report", "report");
        print_row(name, "share of pixels > 1/255 vs offset 0", d[0].share_over, d[1].share_over,
                  "report", "report");
      }
      // docs/fidelity.md: camera-relative, a scene modelled far away renders exactly as at 0.
      if (camera_relative) {
        EXPECT_EQ(d[1].max_diff, 0) << name << ": " << sb::format_diff(d[1]);
      }
    }
  }
}

sb::Scene load_file(const std::string& path) {
  sb::Diagnostics diags;
  auto scene = sb::load_scene(path, diags);
  EXPECT_TRUE(scene) << sb::format_diagnostics(diags);
  return scene ? *scene : sb::Scene{};
}

// Stiff scenes nobody tuned for (tests/data/stiff): a planet-sized ground sphere, a
// metal torus at the camera, a tilted torus in a glass box on a textured floor (the box's
// bottom in the floor plane), and coplanar, touching and nested surfaces. The raw master must
// render each like the float64 reference: 40 dB and at most 0.5% of pixels over 2/255. The thesis's
// intersections are printed beside it, and asserted to fail where the table says they do.
TEST(StabilityScene, StiffScenesAgainstFloat64) {
  const int w = 120, h = 90;
  // What the thesis's formulas do on each: on the planet they read the ground's centre back
  // from the sphere table's surface row ((1 + k) P, common.glsl), which rounds at its radius
  // (5e-4 at 5000) past their fixed 1e-4 offset: shadow acne, 18.4 dB (measured; while the
  // table held the centre, exact integers here by luck, they passed at 81 dB); the torus at the
  // camera is speckled with self-hits; in the glass box 1.3% of pixels are off, though the PSNR
  // holds. The coincident cases (coplanar: a disc, a triangle and a box's bottom in the floor, a
  // disc on a box's top; touching spheres, boxes and floor; nested glass spheres and boxes) are
  // settled by the coincidence rule of scene.glsl, which both share; behind two layers of glass the
  // thesis's offsets still lose 0.64% of pixels.
  const struct {
    const char* name;
    Thesis psnr, share;
  } cases[] = {{"planet", Thesis::Fails, Thesis::Fails},
               {"torus_camera", Thesis::Fails, Thesis::Fails},
               {"torus_glass", Thesis::Passes, Thesis::Fails},
               {"coplanar", Thesis::Passes, Thesis::Passes},
               {"touching", Thesis::Passes, Thesis::Passes},
               {"nested", Thesis::Passes, Thesis::Fails}};
  for (const auto& c : cases) {
    sb::Scene scene =
        load_file(std::string(SB_SOURCE_DIR) + "/tests/data/stiff/" + c.name + ".json");
    sb::ReferenceRequest req;
    req.scene = &scene;
    req.view = scene.camera;
    req.width = w;
    req.height = h;
    sb::Diagnostics diags;
    auto ref = sb::render_reference(req, diags);
    ASSERT_TRUE(ref) << sb::format_diagnostics(diags);
    sb::ImageDiff d[2];
    for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
      sb::Image img = render_baked(scene, with_formulas(bake(scene), f), scene.camera, w, h);
      std::string error;
      auto diff = sb::compare_images(img, ref->image, 2, &error);
      ASSERT_TRUE(diff) << error;
      d[f == Formulas::Robust] = *diff;
    }
    std::string name = std::string("stiff ") + c.name + ", raw vs float64, " + std::to_string(w) +
                       "x" + std::to_string(h);
    check_row(name, "PSNR (dB)", d[0].psnr, d[1].psnr, at_least(40.0), c.psnr);
    check_row(name, "share of pixels > 2/255", d[0].share_over, d[1].share_over, at_most(0.005),
              c.share);
    if (::testing::Test::HasFailure()) {
      std::printf("robust: %s\nthesis: %s\n", sb::format_diff(d[1]).c_str(),
                  sb::format_diff(d[0]).c_str());
    }
  }
}

// A copy of shaders_src/ whose intersect.glsl is the thesis baseline, for compile_variant.
std::filesystem::path shader_dir(Formulas f) {
  if (f == Formulas::Robust) return kShaderDir;
  static const std::filesystem::path dir = [] {
    auto d = sb::test::fresh_temp_dir("shaderbake_thesis_shaders");  // removed at exit
    std::filesystem::copy(kShaderDir, d);
    std::filesystem::copy_file(kShaderDir / "intersect_thesis.glsl", d / "intersect.glsl",
                               std::filesystem::copy_options::overwrite_existing);
    return d;
  }();
  return dir;
}

// glsl100es at mediump (what a host without highp fragment shaders runs) against highp.
TEST(StabilityScene, Glsl100esMediumpAgainstHighp) {
  const int w = 64, h = 48;
  sb::Scene scene = load_shipped("lite");
  sb::ImageDiff diff[2];
  for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
    sb::Image img[2];
    for (bool mediump : {false, true}) {
      sb::CompileOptions options;
      options.target = sb::Target::Glsl100es;
      options.shader_dir = shader_dir(f);
      options.force_mediump = mediump;
      options.validation.driver = false;
      sb::Diagnostics diags;
      auto v = sb::compile_variant(scene, options, diags);
      ASSERT_TRUE(v) << sb::format_diagnostics(diags);
      if (mediump) {
        EXPECT_EQ(v->fragment.find("precision highp float"), std::string::npos)
            << "a mediump fragment shader must not compute in highp";
        EXPECT_NE(v->fragment.find("precision mediump float"), std::string::npos);
      }
      sb::SourceText vertex, fragment;
      vertex.lines = {{v->vertex, {}}};
      fragment.lines = {{v->fragment, {}}};
      sb::RenderRequest r =
          sb_test::render_request(scene, vertex, fragment, w, h, *scene.find_view("front"));
      auto result = sb::render_egl(r, 3, diags);
      ASSERT_TRUE(result) << sb::format_diagnostics(diags);
      img[mediump] = result->image;
      if (std::getenv("SB_STABILITY_IMAGES")) {
        sb::write_png_atomic(std::string("/tmp/glsl100es-") + formulas_name(f) +
                                 (mediump ? "-mediump.png" : "-highp.png"),
                             img[mediump], nullptr);
      }
    }
    std::string error;
    auto d = sb::compare_images(img[0], img[1], 1, &error);
    ASSERT_TRUE(d) << error;
    diff[f == Formulas::Robust] = *d;
  }
  // Mesa's llvmpipe lowers mediump to fp16 (Mesa 22.3), so this is what an fp16 GPU shows. What
  // breaks: with float32's secondary-ray offsets every reflective surface and the floor's
  // shadows are speckled with self-hits (the thesis column); the mediump variant's offsets
  // follow fp16's spacing (SB_MEDIUMP in common.glsl), which leaves the mirrors' and the
  // glass's fine detail and the texture lookups' fp16 rounding. The bound is the measurement
  // (docs/fidelity.md) less a margin: a mediump variant is not a match for highp, but it draws
  // the scene.
  const std::string name = "glsl100es mediump vs highp (llvmpipe, EGL GLES)";
  check_row(name, "PSNR (dB)", diff[0].psnr, diff[1].psnr, at_least(25.0), Thesis::Fails);
  check_row(name, "share of pixels > 1/255", diff[0].share_over, diff[1].share_over, at_most(0.2),
            Thesis::Fails);
}

// The frame-time cost of the robust forms: pro at 400x300 through the raw master, both ways,
// median of several frames. A benchmark (bench/stability.sh), not a timed test.
TEST(StabilityBench, FrameCostOfRobustIntersections) {
  if (!std::getenv("SB_STABILITY_BENCH"))
    GTEST_SKIP() << "set SB_STABILITY_BENCH=1 (bench/stability.sh)";
  sb::Scene scene = load_shipped("pro");
  sb::BakedShader baked = bake(scene);
  const char* views[] = {"front", "cube"};
  // Wall time is at the mercy of whatever else runs on the machine; the process's CPU time
  // (llvmpipe's threads included) per extra frame is the steadier figure: a render with 4
  // extra frames minus one with none, over 4.
  auto cpu_ms = [] {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
           (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
  };
  for (const char* name : views) {
    double wall[2] = {0, 0}, cpu[2] = {0, 0};
    for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
      int k = f == Formulas::Robust;
      sb::BakedShader shader = with_formulas(baked, f);
      double c0 = cpu_ms();
      render_baked(scene, shader, *scene.find_view(name), 400, 300, 0.0, 0);
      double c1 = cpu_ms();
      render_baked(scene, shader, *scene.find_view(name), 400, 300, 0.0, 4, &wall[k]);
      double c2 = cpu_ms();
      cpu[k] = ((c2 - c1) - (c1 - c0)) / 4.0;
    }
    std::printf("FRAMECOST | pro %s 400x300 | %.1f | %.1f | %+.1f%% | %.1f | %.1f | %+.1f%%\n",
                name, wall[0], wall[1], 100.0 * (wall[1] / wall[0] - 1.0), cpu[0], cpu[1],
                100.0 * (cpu[1] / cpu[0] - 1.0));
  }
}

}  // namespace
}  // namespace sbst
