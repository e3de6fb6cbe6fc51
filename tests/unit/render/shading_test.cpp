// Shading against values worked out by hand, independent of the float64 reference (which
// shares the tracer's formulas): the centre pixel of an odd-sized image looks straight down
// the camera's forward axis, so it sees the point of a unit sphere facing the camera, with
// normal (0, 0, 1). The raw master and the float64 reference must both give the analytic
// colour there, to one 8-bit step.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scene/scene.h"
#include "support/render_pair.h"

namespace sb {
namespace {

constexpr int kSize = 33;  // odd: the centre pixel's ray is the forward axis

std::string scene_text(const std::string& material, const std::string& lights,
                       const std::string& extra_objects) {
  return R"({"name": "analytic", "camera": {"position": [0, 0, 5], "target": [0, 0, 0]},
    "settings": {"max_depth": {"value": 2}},
    "sky": {"color": [0.8, 0.6, 0.4]}, "ambient": [0.1, 0.1, 0.1],
    "materials": {"m": )" +
         material + R"(, "black": {"type": "diffuse", "color": [0, 0, 0], "specular": 0}},
    "lights": )" +
         lights + R"(,
    "objects": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"})" +
         extra_objects + "]}";
}

// The light at `degrees` from the normal (0, 0, 1) of the point (0, 0, 1), 100 units away.
std::string light_at(double degrees) {
  double a = degrees * 3.14159265358979323846 / 180.0;
  return "[{\"position\": [" + std::to_string(100.0 * std::sin(a)) + ", 0, " +
         std::to_string(1.0 + 100.0 * std::cos(a)) + "], \"color\": [1, 1, 1]}]";
}

// The centre pixel of the raw master under OSMesa and of the float64 reference.
void expect_centre(const std::string& text, double r, double g, double b, const char* what) {
  Diagnostics diags;
  auto scene = parse_scene(text, "analytic.json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  auto pair = sb_test::render_pair(*scene, kSize, diags);
  ASSERT_TRUE(pair) << format_diagnostics(diags);
  const double expected[3] = {r, g, b};
  std::size_t centre = (static_cast<std::size_t>(kSize / 2) * kSize + kSize / 2) * 4;
  for (int c = 0; c < 3; ++c) {
    double want = std::round(expected[c] * 255.0);
    EXPECT_NEAR(pair->gpu.rgba[centre + c], want, 1.0) << what << ", shader, channel " << c;
    EXPECT_NEAR(pair->cpu.rgba[centre + c], want, 1.0) << what << ", float64, channel " << c;
  }
}

const char* kDiffuse = R"({"type": "diffuse", "color": [0.8, 0.6, 0.4], "specular": 0})";

TEST(AnalyticShading, LambertAtSixtyDegrees) {
  // ambient 0.1 * albedo + albedo * cos 60 = 0.6 * albedo.
  expect_centre(scene_text(kDiffuse, light_at(60), ""), 0.48, 0.36, 0.24, "Lambert at 60");
}

TEST(AnalyticShading, LambertHeadOn) {
  // 0.1 * albedo + albedo * cos 0 = 1.1 * albedo.
  expect_centre(scene_text(kDiffuse, light_at(0), ""), 0.88, 0.66, 0.44, "Lambert at 0");
}

TEST(AnalyticShading, LightBehindTheSurfaceLeavesAmbient) {
  expect_centre(scene_text(kDiffuse, light_at(100), ""), 0.08, 0.06, 0.04, "light behind");
}

TEST(AnalyticShading, ShadowedPointGetsAmbientOnly) {
  // A small sphere halfway to the light blocks it.
  std::string blocker =
      R"(, {"type": "sphere", "centre": [43.3, 0, 26], "radius": 2, "material": "black"})";
  expect_centre(scene_text(kDiffuse, light_at(60), blocker), 0.08, 0.06, 0.04, "shadowed");
}

TEST(AnalyticShading, MirrorAtNormalIncidenceReflectsF0) {
  // Schlick at cos 1 is f0: the reflected ray goes back past the camera into the sky.
  const char* mirror = R"({"type": "mirror", "color": [0.25, 0.25, 1.0], "specular": 0})";
  expect_centre(scene_text(mirror, light_at(60), ""), 0.2, 0.15, 0.4, "mirror head-on");
}

}  // namespace
}  // namespace sb
