// The generated-scene equivalence suite: seeded random scenes (tests/gensuite/
// scene_gen.h), each checked by check_scene (check.h): optimised against raw with a maximum
// difference of 0, EGL GLES against OSMesa the same, the hierarchy against the flat loops
// within its measured shape bound, and the float64 reference measured. The scenes a sweep once
// found failing, shrunk, are kept in tests/data/gensuite/ and run here as well. bench/gensuite.sh
// runs thousands of seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "gensuite/check.h"
#include "gensuite/scene_gen.h"
#include "scene/scene.h"
#include "support/temp_dir.h"

namespace sb::gen {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = SB_SOURCE_DIR;
// Seeds 0..9 run in both builds; 10..49 (MoreSeeds) in the normal build only: under the
// sanitizers they would add about ten minutes and exercise no code the first ten do not.
constexpr int kFirstSeeds = 10;
constexpr int kSeeds = 50;

// Each failing comparison fails the test, named with its frame and with its images written to
// a fresh temporary folder.
// scene_text: the scene file's text, for the softpipe check (a child process renders it); empty
// to leave that check out.
void expect_passes(const Scene& scene, const std::string& label, bool opt_levels,
                   const std::string& scene_text = "") {
  CheckOptions options;
  options.shader_dir = kSourceDir / "shaders_src";
  options.opt_levels = opt_levels;
  if (!scene_text.empty()) {
    options.softpipe_cli = SB_SHADERBAKE_EXE;
    options.scene_text = scene_text;
  }
  SceneReport report = check_scene(scene, options);
  ASSERT_TRUE(report.error.empty()) << label << ": " << report.error;
  std::int64_t pixels = 0;
  int identical = 0, owed = 0;
  double worst_ref = 1e9;
  for (const Comparison& c : report.comparisons) {
    pixels += c.diff.pixels;
    if (c.owed == Owed::Identical) {
      ++owed;
      identical += c.diff.max_diff == 0;
    }
    if (c.owed == Owed::Measured) worst_ref = std::min(worst_ref, c.diff.psnr);
    if (within_bound(c)) continue;
    fs::path dir = sb::test::fresh_temp_dir("shaderbake_gensuite");
    std::string images = dir.empty() ? "" : write_failure_images(c, dir, "failure");
    ADD_FAILURE() << label << ": " << c.what << ", " << c.frame << ": " << format_diff(c.diff)
                  << "\n"
                  << images;
  }
  std::printf(
      "GENSUITE | %s | %s | %d frames | %lld pixels compared | %d of %d owed identical | "
      "raw vs float64 worst %.1f dB\n",
      label.c_str(), report.acceleration.c_str(), report.frames, static_cast<long long>(pixels),
      identical, owed, worst_ref);
}

class Generated : public ::testing::TestWithParam<int> {};

TEST_P(Generated, OptimisedRendersLikeRaw) {
  std::uint64_t seed = static_cast<std::uint64_t>(GetParam());
  std::string text = generate_scene_text(seed);
  Diagnostics diags;
  auto scene = parse_scene(text, "gen" + std::to_string(seed) + ".json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags) << "\n" << text;
  // glsl330 at every --opt level and glsl100es at speed for every fifth seed, softpipe for
  // every tenth (bench/gensuite.sh: every seed).
  expect_passes(*scene, "seed " + std::to_string(seed), seed % 5 == 0,
                seed % 10 == 0 ? text : std::string());
}

INSTANTIATE_TEST_SUITE_P(Seeds, Generated, ::testing::Range(0, kFirstSeeds));
INSTANTIATE_TEST_SUITE_P(MoreSeeds, Generated, ::testing::Range(kFirstSeeds, kSeeds));

std::vector<std::string> regression_files() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(fs::path(SB_TEST_DATA_DIR) / "gensuite")) {
    if (e.path().extension() == ".json") out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class Regression : public ::testing::TestWithParam<std::string> {};

TEST_P(Regression, OptimisedRendersLikeRaw) {
  Diagnostics diags;
  auto scene = load_scene(fs::path(SB_TEST_DATA_DIR) / "gensuite" / GetParam(), diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  expect_passes(*scene, GetParam(), true);
}

INSTANTIATE_TEST_SUITE_P(Shrunk, Regression, ::testing::ValuesIn(regression_files()),
                         [](const auto& info) {
                           std::string n = info.param.substr(0, info.param.size() - 5);
                           for (char& c : n) {
                             if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Regression);

// The generator is deterministic: a seed names one scene, on every machine.
TEST(Generator, SameSeedSameScene) {
  EXPECT_EQ(generate_scene_text(7), generate_scene_text(7));
  EXPECT_NE(generate_scene_text(7), generate_scene_text(8));
}

// Over the suite's seeds the generator makes every pattern it knows, so none of the nasty cases
// silently drops out of the suite.
TEST(Generator, CoversEveryPattern) {
  std::set<std::string> seen;
  std::set<std::string> types, materials;
  for (int seed = 0; seed < kSeeds; ++seed) {
    SceneTraits traits;
    auto json = generate_scene(static_cast<std::uint64_t>(seed), &traits);
    seen.insert(traits.patterns.begin(), traits.patterns.end());
    for (const auto& o : json["objects"]) types.insert(o["type"].get<std::string>());
    for (const auto& [name, m] : json["materials"].items())
      materials.insert(m["type"].get<std::string>());
  }
  for (const char* p : {"planet_ground", "tilted_plane", "motion", "tilted_torus", "box_on_plane",
                        "disc_in_plane", "touching_spheres", "nested_glass", "torus_in_glass",
                        "camera_in_glass", "torus_at_camera", "camera_in_box", "far_from_origin"}) {
    EXPECT_TRUE(seen.count(p)) << "no scene of the first " << kSeeds << " has " << p;
  }
  EXPECT_EQ(types.size(), 6u);
  EXPECT_EQ(materials.size(), 5u);
}

}  // namespace
}  // namespace sb::gen
