// The float64 reference tracer: it renders what the shader renders (to within float32's error),
// the same image however many threads draw it, its intersection functions give the analytic
// answers, and `shaderbake reference` writes PNG and raw float output or reports bad input.
#include "reference/reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/fsutil.h"
#include "pipeline/bake.h"
#include "render/render.h"
#include "scene/scene.h"
#include "support/render_request.h"
#include "support/temp_dir.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using glm::dvec3;
using glm::dvec4;

const fs::path kSourceDir = SB_SOURCE_DIR;

Scene load(const std::string& name) {
  Diagnostics diags;
  auto s = load_scene(kSourceDir / "variants" / (name + ".json"), diags);
  EXPECT_TRUE(s) << format_diagnostics(diags);
  return s ? *s : Scene{};
}

ReferenceResult reference(const Scene& scene, const std::string& view, int w, int h,
                          int threads = 2, std::map<std::string, int> settings = {}) {
  ReferenceRequest r;
  r.scene = &scene;
  r.view = *scene.find_view(view);
  r.width = w;
  r.height = h;
  r.threads = threads;
  r.settings = settings;
  Diagnostics diags;
  auto result = render_reference(r, diags);
  EXPECT_TRUE(result) << format_diagnostics(diags);
  return result ? *result : ReferenceResult{};
}

TEST(Reference, MatchesTheShaderToWithinFloat32) {
  for (const char* name : {"lite", "pro"}) {
    Scene scene = load(name);
    Diagnostics diags;
    auto baked = bake_scene(scene, BakeOptions{kSourceDir / "shaders_src"}, diags);
    ASSERT_TRUE(baked) << format_diagnostics(diags);
    for (const char* view : {"front", "mirror"}) {
      RenderRequest r = sb_test::render_request(scene, baked->vertex, baked->fragment, 80, 60,
                                                *scene.find_view(view));
      auto gpu = render_osmesa(r, diags);
      ASSERT_TRUE(gpu) << format_diagnostics(diags);
      ReferenceResult ref = reference(scene, view, 80, 60);
      std::string error;
      auto d = compare_images(ref.image, gpu->image, 1, &error);
      ASSERT_TRUE(d) << error;
      std::printf("reference vs shader, %s %s 80x60: %s\n", name, view, format_diff(*d).c_str());
      // A different tracer would differ everywhere; float32 rounding differs in a few edge
      // pixels (silhouettes, shadow terminators) only.
      EXPECT_GE(d->psnr, 45.0) << name << " " << view;
      EXPECT_LE(d->share_over, 0.01) << name << " " << view;
    }
  }
}

// A grid of glass balls with a high index (F0 = 0.72): a ray reflects from ball to ball, and
// every hit leaves its refracted ray waiting with a weight that shows, so at depth D rays of
// every level 2..D wait at once, as many as the shader's stack holds (max_depth - 1, kept
// without their levels: trace.glsl). The reference keeps an unbounded stack with a level per
// entry: the two agree only if no ray is lost, and a stack one entry short, the same text
// otherwise, must not (6% of pixels when written).
std::string glass_grid_scene() {
  std::string objects = R"({"type": "plane", "point": [0, -2, 0], "normal": [0, 1, 0],
                            "material": "floor"},
                           {"type": "sphere", "centre": [0, 1, -9], "radius": 2,
                            "material": "red"})";
  for (int x = -2; x < 2; ++x) {
    for (int y = 0; y < 3; ++y) {
      for (int z = 0; z < 3; ++z) {
        objects +=
            ", {\"type\": \"sphere\", \"radius\": 0.55, \"material\": \"glass\", "
            "\"centre\": [" +
            std::to_string(x * 1.3 + 0.65) + ", " + std::to_string(y * 1.3 - 0.5) + ", " +
            std::to_string(-3 - z * 1.3) + "]}";
      }
    }
  }
  return R"({
    "name": "glass_grid",
    "camera": {"position": [0.3, 1.0, 1.5], "target": [0, 0.7, -4]},
    "settings": {"max_depth": {"value": 5, "mode": "live", "max": 5}},
    "materials": {
      "glass": {"type": "glass", "ior": 12, "color": [1, 1, 1]},
      "red": {"type": "diffuse", "color": [0.9, 0.2, 0.1]},
      "floor": {"type": "diffuse", "color": [0.3, 0.7, 0.3]}
    },
    "lights": [{"position": [4, 8, 3], "color": [0.9, 0.9, 0.9]}],
    "objects": [)" +
         objects + "]}";
}

TEST(Reference, TheTraceStackLosesNoRayAtItsFullDepth) {
  const std::string text = glass_grid_scene();
  Diagnostics diags;
  auto scene = parse_scene(text, "glass_grid.json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  auto baked = bake_scene(*scene, BakeOptions{kSourceDir / "shaders_src"}, diags);
  ASSERT_TRUE(baked) << format_diagnostics(diags);
  const std::string full = "const int SB_STACK_SIZE = 4;";
  ASSERT_NE(baked->fragment.str().find(full), std::string::npos);
  ReferenceResult ref = reference(*scene, "default", 160, 120, 2, {{"cfg_depth", 5}});
  auto render = [&](const SourceText& fragment) {
    RenderRequest r =
        sb_test::render_request(*scene, baked->vertex, fragment, 160, 120, scene->camera);
    r.settings = {{"cfg_depth", 5}};
    auto gpu = render_osmesa(r, diags);
    EXPECT_TRUE(gpu) << format_diagnostics(diags);
    std::string error;
    auto d = compare_images(ref.image, gpu ? gpu->image : Image{}, 1, &error);
    EXPECT_TRUE(d) << error;
    return d ? *d : ImageDiff{};
  };
  ImageDiff right = render(baked->fragment);
  std::printf("stack 4 vs reference: %s\n", format_diff(right).c_str());
  // The bound MatchesTheShaderToWithinFloat32 holds the shader to.
  EXPECT_GE(right.psnr, 45.0);
  EXPECT_LE(right.share_over, 0.01);
  SourceText short_stack = baked->fragment;
  for (SourceLine& line : short_stack.lines) {
    if (line.text == full) line.text = "const int SB_STACK_SIZE = 3;";
  }
  ImageDiff lost = render(short_stack);
  std::printf("stack 3 vs reference: %s\n", format_diff(lost).c_str());
  EXPECT_GT(lost.share_over, 0.05) << "the scene does not fill the stack: the test sees nothing";
}

TEST(Reference, SettingsChangeTheImage) {
  Scene scene = load("lite");
  ReferenceResult on = reference(scene, "front", 48, 36, 2, {{"cfg_shadows", 1}});
  ReferenceResult off = reference(scene, "front", 48, 36, 2, {{"cfg_shadows", 0}});
  ReferenceResult mode = reference(scene, "front", 48, 36, 2, {{"cfg_color_mode", 1}});
  std::string error;
  EXPECT_GT(compare_images(on.image, off.image, 1, &error)->pixels_over, 20);
  EXPECT_GT(compare_images(on.image, mode.image, 1, &error)->pixels_over, 100);
  // BRB: red comes from blue, blue stays blue.
  for (std::size_t i = 0; i < on.linear_rgb.size(); i += 3) {
    EXPECT_EQ(mode.linear_rgb[i], on.linear_rgb[i + 2]);
    EXPECT_EQ(mode.linear_rgb[i + 1], on.linear_rgb[i]);
  }
}

TEST(Reference, ThreadsDoNotChangeTheImage) {
  Scene scene = load("pro");
  ReferenceResult one = reference(scene, "cube", 40, 30, 1);
  ReferenceResult three = reference(scene, "cube", 40, 30, 3);
  EXPECT_EQ(one.image.rgba, three.image.rgba);
  EXPECT_EQ(one.linear_rgb, three.linear_rgb);
  ASSERT_EQ(one.linear_rgb.size(), 40u * 30u * 3u);
  for (std::size_t i = 0; i < one.linear_rgb.size(); ++i) {
    float c = one.linear_rgb[i];
    ASSERT_TRUE(c >= 0.0f && c <= 1.0f) << i;
    EXPECT_EQ(one.image.rgba[i / 3 * 4 + i % 3], static_cast<int>(std::lround(c * 255.0)));
  }
}

TEST(Reference, IntersectionsGiveTheAnalyticAnswers) {
  ref::Ray r{dvec3(0.0, 0.0, 10.0), dvec3(0.0, 0.0, -1.0)};
  EXPECT_NEAR(ref::hit_sphere(r, dvec4(0.0, 0.0, 0.0, 2.0), 0.0), 8.0, 1e-12);
  EXPECT_NEAR(ref::hit_sphere({dvec3(0.0), dvec3(1.0, 0.0, 0.0)}, dvec4(0.0, 0.0, 0.0, 2.0), 0.0),
              2.0, 1e-12);  // from inside: the far root
  EXPECT_GE(ref::hit_sphere(r, dvec4(0.0, 3.0, 0.0, 2.0), 0.0), ref::kRefInf);
  EXPECT_NEAR(ref::hit_plane(r, dvec4(0.0, 0.0, 1.0, -1.0), 0.0), 11.0, 1e-12);
  EXPECT_GE(ref::hit_plane({dvec3(0.0), dvec3(1.0, 0.0, 0.0)}, dvec4(0.0, 1.0, 0.0, 1.0), 0.0),
            ref::kRefInf);  // parallel
  EXPECT_NEAR(ref::hit_disc(r, dvec4(0.0, 0.5, 0.0, 1.0), dvec3(0.0, 0.0, 1.0), 0.0), 10.0, 1e-12);
  EXPECT_GE(ref::hit_disc(r, dvec4(0.0, 1.5, 0.0, 1.0), dvec3(0.0, 0.0, 1.0), 0.0), ref::kRefInf);
  // Triangle in z = 0 spanning (-1,-1), (1,-1), (0,1): hit at t = 10, miss beside it; both sides.
  dvec3 v0(-1.0, -1.0, 0.0), e1(2.0, 0.0, 0.0), e2(1.0, 2.0, 0.0);
  EXPECT_NEAR(ref::hit_triangle(r, v0, e1, e2, 0.0), 10.0, 1e-12);
  EXPECT_NEAR(ref::hit_triangle({dvec3(0.0, 0.0, -4.0), dvec3(0.0, 0.0, 1.0)}, v0, e1, e2, 0.0),
              4.0, 1e-12);
  EXPECT_GE(ref::hit_triangle({dvec3(2.0, 0.0, 10.0), dvec3(0.0, 0.0, -1.0)}, v0, e1, e2, 0.0),
            ref::kRefInf);
  // Torus R = 1, r = 0.25 around z: from (0, 0, 10) down the axis it misses (the hole); from
  // (1, 0, 10) it hits the tube's top at z = 0.25; sideways from x = 5 the outer wall at 1.25.
  glm::dmat3 frame(1.0);
  EXPECT_GE(ref::hit_torus(r, dvec3(0.0), frame, 1.0, 0.25, 0.0), ref::kRefInf);
  EXPECT_NEAR(ref::hit_torus({dvec3(1.0, 0.0, 10.0), dvec3(0.0, 0.0, -1.0)}, dvec3(0.0), frame, 1.0,
                             0.25, 0.0),
              9.75, 1e-9);
  EXPECT_NEAR(ref::hit_torus({dvec3(5.0, 0.0, 0.0), dvec3(-1.0, 0.0, 0.0)}, dvec3(0.0), frame, 1.0,
                             0.25, 0.0),
              3.75, 1e-9);
  EXPECT_NEAR(ref::hit_torus_exact({dvec3(5.0, 0.0, 0.0), dvec3(-1.0, 0.0, 0.0)}, dvec3(0.0), frame,
                                   1.0, 0.25, 0.0),
              3.75, 1e-9);
  EXPECT_NEAR(ref::torus_signed_distance(dvec3(1.0, 0.0, 0.0), dvec3(0.0), frame, 1.0, 0.25), -0.25,
              1e-12);
  // Refraction: straight through at normal incidence, total internal reflection past 41.8 deg.
  dvec3 n(0.0, -1.0, 0.0);
  EXPECT_NEAR(glm::length(ref::refract(dvec3(0.0, 1.0, 0.0), n, 1.5) - dvec3(0.0, 1.0, 0.0)), 0.0,
              1e-12);
  double s = std::sin(0.75);  // 43 degrees
  EXPECT_EQ(ref::refract(dvec3(s, std::cos(0.75), 0.0), n, 1.5), dvec3(0.0));
}

TEST(Reference, BadRequestsAreErrors) {
  Scene scene = load("lite");
  ReferenceRequest r;
  r.scene = &scene;
  r.view = scene.camera;
  r.width = 0;
  r.height = 10;
  Diagnostics diags;
  EXPECT_FALSE(render_reference(r, diags));
  EXPECT_NE(format_diagnostics(diags).find("error: reference: image size"), std::string::npos);
  r.width = 8;
  r.settings["cfg_depth"] = 9;
  Diagnostics d2;
  EXPECT_FALSE(render_reference(r, d2));
  EXPECT_NE(format_diagnostics(d2).find("depth must be in 1..8"), std::string::npos);
  r.scene = nullptr;
  Diagnostics d3;
  EXPECT_FALSE(render_reference(r, d3));
}

std::string run(const std::string& args, int* rc) {
  // Each run its own output file: the two ReferenceCli tests may run at once.
  std::string out = (sb::test::fresh_temp_dir("sb_reference_cli_out") / "out.txt").string();
  std::string cmd =
      std::string("'") + SB_SHADERBAKE_EXE + "' reference " + args + " > '" + out + "' 2>&1";
  *rc = std::system(cmd.c_str());
  std::string error;
  return read_file(out, &error).value_or("");
}

TEST(ReferenceCli, WritesPngAndRawFloats) {
  fs::path dir = sb::test::fresh_temp_dir("sb_reference_cli");
  std::string scene = (kSourceDir / "variants" / "lite.json").string();
  int rc = 0;
  std::string out = run("--scene '" + scene + "' --view gold --size 24x18 --set shadows=off -o '" +
                            (dir / "a.png").string() + "' --raw '" + (dir / "a.pfm").string() + "'",
                        &rc);
  ASSERT_EQ(rc, 0) << out;
  std::string error;
  auto png = read_png(dir / "a.png", &error);
  ASSERT_TRUE(png) << error;
  EXPECT_EQ(png->width, 24);
  EXPECT_EQ(png->height, 18);
  auto pfm = read_file(dir / "a.pfm", &error);
  ASSERT_TRUE(pfm) << error;
  const std::string header = "PF\n24 18\n-1.0\n";
  ASSERT_EQ(pfm->substr(0, header.size()), header);
  ASSERT_EQ(pfm->size(), header.size() + 24 * 18 * 3 * 4);
  // PFM rows run bottom to top: its first pixel is the PNG's bottom-left one.
  float first[3];
  std::memcpy(first, pfm->data() + header.size(), sizeof first);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(png->rgba[(17 * 24) * 4 + k], std::lround(first[k] * 255.0f)) << k;
  }

  rc = 0;
  out = run("--scene '" + scene + "' --camera 0,3,12:0,1,0 --size 8x6 -o '" +
                (dir / "b.png").string() + "' --raw '" + (dir / "b.f32").string() + "'",
            &rc);
  ASSERT_EQ(rc, 0) << out;
  auto f32 = read_file(dir / "b.f32", &error);
  ASSERT_TRUE(f32) << error;
  EXPECT_EQ(f32->size(), 8u * 6u * 3u * 4u);
}

TEST(ReferenceCli, BadInputIsAnErrorAndWritesNothing) {
  fs::path dir = sb::test::fresh_temp_dir("sb_reference_cli_bad");
  std::string scene = (kSourceDir / "variants" / "lite.json").string();
  std::string png = (dir / "x.png").string();
  struct Case {
    std::string args, message;
  } cases[] = {
      {"--scene '" + scene + "' --view nowhere --size 8x6 -o '" + png + "'",
       "error: the scene has no view \"nowhere\""},
      {"--scene '" + scene + "' --size 8 -o '" + png + "'", "error: --size must be WxH"},
      {"--scene '" + scene + "' --size 8x6 --set depth=12 -o '" + png + "'",
       "error: depth must be in 1..8"},
      {"--scene '" + scene + "' --size 8x6 -o '" + png + "' --raw '" + (dir / "x.exr").string() +
           "'",
       "error: --raw must end in .pfm or .f32"},
      {"--scene '" + (dir / "missing.json").string() + "' --size 8x6 -o '" + png + "'", "error:"},
  };
  for (const auto& c : cases) {
    int rc = 0;
    std::string out = run(c.args, &rc);
    EXPECT_NE(rc, 0) << c.args;
    EXPECT_NE(out.find(c.message), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(png)) << c.args;
  }
}

}  // namespace
}  // namespace sb
