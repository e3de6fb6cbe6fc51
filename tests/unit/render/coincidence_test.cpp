// docs/scene-format.md, "Coincident surfaces": a hit within 2^-18 of the nearest so far,
// relative to the larger of that distance and the ray origin's largest coordinate, goes to the
// object that comes first; beyond that margin the nearer hit wins. Checked on the centre pixel
// of two diffuse planes, a red one first in `objects` a depth d below a green one, the camera
// looking down at them, in the raw master (flat loops and BVH) and in the float64 reference;
// and, for the BVH's walk, of a red disc under a green triangle in leaves of their own.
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

// The same pair for the BVH, which holds no plane: a red disc (discs come before triangles in
// the tables) a depth d below a green triangle, each in a leaf of its own (a leaf holds one
// kind), seen from `distance` away at 53 degrees below the horizon. Their centres sit on either
// side of the centre ray (the disc at x = side, the triangle at -side), so one of the two sides has
// the walk reach the green triangle's leaf first: the red disc's box then starts just beyond the
// best hit and must still be entered.
std::string disc_under_triangle(double side, double d, double distance, const char* acceleration) {
  const std::string dx = std::to_string(side), tx = std::to_string(-side);
  const std::string left = std::to_string(-side - 3), right = std::to_string(-side + 3);
  return R"({"name": "coincident", "origin": "world", "acceleration": ")" +
         std::string(acceleration) + R"(",
    "camera": {"position": [0, )" +
         std::to_string(0.8 * distance) + ", " + std::to_string(0.5 - 0.6 * distance) +
         R"(], "target": [0, 0, 0.5]},
    "settings": {"max_depth": {"value": 1}}, "ambient": [0.1, 0.1, 0.1],
    "materials": {"red": {"type": "diffuse", "color": [1, 0, 0], "specular": 0},
                  "green": {"type": "diffuse", "color": [0, 1, 0], "specular": 0}},
    "lights": [{"position": [0, 10, 0], "color": [1, 1, 1]}],
    "objects": [
      {"type": "disc", "centre": [)" +
         dx + ", " + std::to_string(-d) +
         R"(, 0.5], "normal": [0, 1, 0], "radius": 2, "material": "red"},
      {"type": "triangle", "vertices": [[)" +
         left + ", 0, -2], [" + right + ", 0, -2], [" + tx +
         R"(, 0, 4]], "material": "green"},
      {"type": "sphere", "centre": [0, 0.5, -40], "radius": 0.25, "material": "red"}
    ]})";
}

// "red" or "green": which surface the centre pixel shows, in the shader and in the reference.
void expect_winner_in(const std::string& scene_text, const std::string& what,
                      const std::string& want) {
  Diagnostics diags;
  auto scene = parse_scene(scene_text, "coincident.json", diags);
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

void expect_winner(double x, double d, const char* acceleration, const std::string& want) {
  expect_winner_in(two_planes(x, d, acceleration),
                   "x " + std::to_string(x) + ", d " + std::to_string(d) + ", " + acceleration,
                   want);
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

// The BVH walk skips a box that starts beyond the best hit plus the margin, not beyond the best
// hit: an earlier object in a later leaf, within the margin, still wins (bench/mutants.sh's
// bvh-box-no-margin). The bake pads each box by 2^-16 of its size and distance from the origin
// (about 6e-5 here), which covers the margin near the camera; from 10000 away the margin is
// 2^-18 * 10000 (about 0.038) and a disc 0.01 below the triangle (0.0125 along the ray) lies
// outside the padding but within the margin. The flat loops are held to the same.
TEST(CoincidentSurfaces, AnEarlierObjectInALaterBvhLeafStillWins) {
  struct Case {
    double distance, within, beyond;
  };
  for (const char* acceleration : {"none", "bvh"}) {
    for (const Case& c : {Case{1.0, 1.5e-6, 1e-5}, Case{10000.0, 0.01, 0.2}}) {
      for (double side : {1.0, -1.0}) {
        const std::string what = std::string(acceleration) + ", camera " +
                                 std::to_string(c.distance) + " away, disc at x " +
                                 std::to_string(side);
        expect_winner_in(disc_under_triangle(side, c.within, c.distance, acceleration),
                         what + ", d " + std::to_string(c.within), "red");
        expect_winner_in(disc_under_triangle(side, c.beyond, c.distance, acceleration),
                         what + ", d " + std::to_string(c.beyond), "green");
      }
    }
  }
}

}  // namespace
}  // namespace sb
