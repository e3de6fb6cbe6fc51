// docs/scene-format.md, "Coincident surfaces": a hit within 2^-18 of the nearest so far,
// relative to the larger of that distance and the ray origin's largest coordinate, goes to the
// object that comes first; beyond that margin the nearer hit wins. Checked on the centre pixel
// of two diffuse planes, a red one first in `objects` a depth d below a green one, the camera
// looking down at them, in the raw master (flat loops and BVH) and in the float64 reference.
// The margins are worked out here from the documented rule, not read from the shader.
#include <gtest/gtest.h>

#include <string>

#include "scene/scene.h"
#include "support/render_pair.h"

namespace sb {
namespace {

constexpr int kSize = 33;  // odd: the centre pixel's ray is the camera's forward axis

// The camera at (x, 1, 0) looks at (x, 0, 0.5): the centre ray meets the green plane y = 0 at
// t = sqrt(1.25) and the red plane y = -d at t(1 + d), so the two hits are 1.118 d apart, and
// the margin is 2^-18 * max(t, |x|, 1).
std::string two_planes(double x, double d, const char* acceleration) {
  const std::string sx = std::to_string(x);
  return R"({"name": "coincident", "origin": "world", "acceleration": ")" +
         std::string(acceleration) + R"(",
    "camera": {"position": [)" +
         sx + R"(, 1, 0], "target": [)" + sx + R"(, 0, 0.5]},
    "settings": {"max_depth": {"value": 1}}, "ambient": [0.1, 0.1, 0.1],
    "materials": {"red": {"type": "diffuse", "color": [1, 0, 0], "specular": 0},
                  "green": {"type": "diffuse", "color": [0, 1, 0], "specular": 0}},
    "lights": [{"position": [)" +
         sx + R"(, 10, 0], "color": [1, 1, 1]}],
    "objects": [
      {"type": "plane", "point": [)" +
         sx + ", " + std::to_string(-d) +
         R"(, 0], "normal": [0, 1, 0], "material": "red"},
      {"type": "plane", "point": [)" +
         sx + R"(, 0, 0], "normal": [0, 1, 0], "material": "green"},
      {"type": "sphere", "centre": [)" +
         sx + R"(, 0.5, -40], "radius": 0.25, "material": "red"}
    ]})";
}

// "red" or "green": which plane the centre pixel shows, in the shader and in the reference.
void expect_winner(double x, double d, const char* acceleration, const std::string& want) {
  const std::string what =
      "x " + std::to_string(x) + ", d " + std::to_string(d) + ", " + acceleration;
  Diagnostics diags;
  auto scene = parse_scene(two_planes(x, d, acceleration), "coincident.json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  auto pair = sb_test::render_pair(*scene, kSize, diags);
  ASSERT_TRUE(pair) << format_diagnostics(diags);
  const std::size_t centre = (static_cast<std::size_t>(kSize / 2) * kSize + kSize / 2) * 4;
  for (const auto* image : {&pair->gpu, &pair->cpu}) {
    const int r = image->rgba[centre], g = image->rgba[centre + 1];
    EXPECT_EQ(r > g ? "red" : "green", want)
        << what << (image == &pair->gpu ? ", shader" : ", float64") << ": rgb " << r << " " << g
        << " " << int(image->rgba[centre + 2]);
  }
}

// Near the origin the margin is 2^-18 * 1.118 (about 4.3e-6): planes 1.5e-6 apart are one
// surface (the first object, red), 1e-5 apart two (the nearer, green).
TEST(CoincidentSurfaces, WithinTheMarginTheFirstObjectWins) {
  for (const char* acceleration : {"none", "bvh"}) {
    expect_winner(0.0, 1.5e-6, acceleration, "red");
    expect_winner(0.0, 1e-5, acceleration, "green");
  }
}

// At x = 10000 the ray origin's coordinate sets the margin: 2^-18 * 10000 (about 0.038), so
// planes 0.01 apart are one surface there, though far beyond 2^-18 of the distance (1.1); 0.2
// apart they are two.
TEST(CoincidentSurfaces, TheMarginGrowsWithTheRayOrigin) {
  for (const char* acceleration : {"none", "bvh"}) {
    expect_winner(10000.0, 0.01, acceleration, "red");
    expect_winner(10000.0, 0.2, acceleration, "green");
  }
}

}  // namespace
}  // namespace sb
