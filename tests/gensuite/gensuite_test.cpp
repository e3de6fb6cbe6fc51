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
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gensuite/check.h"
#include "gensuite/scene_gen.h"
#include "pipeline/bake.h"
#include "pipeline/pipeline.h"
#include "pipeline/target.h"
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

// The comparisons check_scene owes this scene, by name, each with its count of frames: counted
// here from check.h's contract, not from what check.cpp did, so a comparison that silently did
// not run (a job left out, a render that came back short) fails the test.
std::map<std::string, int> owed_comparisons(const Scene& scene, const CheckOptions& options,
                                            int frames) {
  std::map<std::string, int> want;
  Diagnostics diags;
  auto raw = bake_scene(scene, BakeOptions{options.shader_dir}, diags);
  if (!raw) return want;
  auto shape = [&](const std::string& what) {
    want[what] = frames;
    want[what + ", precise"] = frames;
  };
  if (raw->acceleration == "bvh") {
    shape("bvh vs flat (raw)");
    if (raw->data.empty()) shape("texture vs code (raw)");
  }
  auto job = [&](Target t, OptLevel level) {
    CompileOptions co;
    co.target = t;
    co.opt = level;
    const std::string name =
        std::string(target_info(t).name) +
        (level == kDefaultOptLevel ? "" : " --opt " + std::string(opt_level_name(level)));
    want[name + " vs its bake (OSMesa)"] = frames;
    if (level != kDefaultOptLevel) return;
    if (options.egl && target_info(t).es) want[name + " EGL GLES vs OSMesa"] = frames;
    BakeOptions bo = bake_options(co);
    if (bo.table_functions || bo.mediump) shape(name + "'s bake vs raw");
  };
  for (Target t : all_targets()) job(t, kDefaultOptLevel);
  const auto others = other_level_jobs();
  if (options.opt_levels) {
    for (auto [t, level] : others) job(t, level);
  } else if (options.level_job >= 0) {
    auto [t, level] = others[static_cast<std::size_t>(options.level_job) % others.size()];
    job(t, level);
  }
  if (!options.softpipe_cli.empty()) {
    std::vector<std::string> labels;
    int plain = 0;
    for (const FrameSpec& f : scene_frames(scene, &labels)) plain += f.settings.empty();
    want["glsl330 softpipe vs llvmpipe"] = plain;
  }
  if (options.reference) want["raw vs float64"] = frames;
  return want;
}

// Each failing comparison fails the test, named with its frame and with its images written to
// a fresh temporary folder.
// scene_text: the scene file's text, for the softpipe check (a child process renders it); empty
// to leave that check out.
// level_job: -1 for every target at every level, else the one (target, level) of
// other_level_jobs() it numbers.
void expect_passes(const Scene& scene, const std::string& label, int level_job,
                   const std::string& scene_text = "") {
  CheckOptions options;
  options.shader_dir = kSourceDir / "shaders_src";
  options.opt_levels = level_job < 0;
  options.level_job = level_job;
  if (!scene_text.empty()) {
    options.softpipe_cli = SB_SHADERBAKE_EXE;
    options.scene_text = scene_text;
  }
  SceneReport report = check_scene(scene, options);
  ASSERT_TRUE(report.error.empty()) << label << ": " << report.error;
  std::map<std::string, int> ran;
  for (const Comparison& c : report.comparisons) ++ran[c.what];
  EXPECT_EQ(ran, owed_comparisons(scene, options, report.frames)) << label;
  EXPECT_GT(report.frames, 0) << label;
  std::int64_t pixels = 0;
  int identical = 0, owed = 0;
  double worst_ref = 1e9, shape_over = 0, shape_changed = 0;
  for (const Comparison& c : report.comparisons) {
    pixels += c.diff.pixels;
    if (c.owed == Owed::DriverShape) {
      shape_over = std::max(shape_over, c.diff.share_over);
      shape_changed = std::max(shape_changed, c.share_changed);
    }
    if (c.owed == Owed::Identical) {
      ++owed;
      identical += c.diff.max_diff == 0;
    }
    if (c.owed == Owed::Measured) worst_ref = std::min(worst_ref, c.diff.psnr);
    if (within_bound(c)) continue;
    fs::path dir = sb::test::kept_temp_dir("shaderbake_gensuite");
    std::string images = dir.empty() ? "" : write_failure_images(c, dir, "failure");
    ADD_FAILURE() << label << ": " << c.what << ", " << c.frame << ": " << format_diff(c.diff)
                  << ", " << 100.0 * c.share_changed << "% of pixels changed at all\n"
                  << images;
  }
  std::printf(
      "GENSUITE | %s | %s | %d frames | %lld pixels compared | %d of %d owed identical | "
      "shapes worst %.2f%% over 2/255, %.2f%% changed | raw vs float64 worst %.1f dB\n",
      label.c_str(), report.acceleration.c_str(), report.frames, static_cast<long long>(pixels),
      identical, owed, 100.0 * shape_over, 100.0 * shape_changed, worst_ref);
}

class Generated : public ::testing::TestWithParam<int> {};

TEST_P(Generated, OptimisedRendersLikeRaw) {
  std::uint64_t seed = static_cast<std::uint64_t>(GetParam());
  std::string text = generate_scene_text(seed);
  Diagnostics diags;
  auto scene = parse_scene(text, "gen" + std::to_string(seed) + ".json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags) << "\n" << text;
  // One target at one other --opt level per seed, rotating, so that seeds 0..7 (and so the
  // sanitizer build's ten) hold every target at every level; softpipe for every tenth seed
  // (bench/gensuite.sh: everything for every seed).
  expect_passes(*scene, "seed " + std::to_string(seed), static_cast<int>(seed),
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
  expect_passes(*scene, GetParam(), -1);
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

// Runs `what` and `what, precise` on a known failure: the first must break its bound on some
// frame (else `fixed` says what to do), the second must be identical on every frame.
void expect_known_failure(const std::string& file, const std::string& what, int width, int height,
                          const std::string& fixed) {
  Diagnostics diags;
  auto scene = load_scene(fs::path(SB_TEST_DATA_DIR) / "gensuite/known_failures" / file, diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  CheckOptions options;
  options.shader_dir = kSourceDir / "shaders_src";
  if (width > 0) {
    options.width = width;
    options.height = height;
  }
  options.egl = false;
  options.reference = false;
  options.opt_levels = false;
  options.only = what;
  SceneReport report = check_scene(*scene, options);
  ASSERT_TRUE(report.error.empty()) << report.error;
  for (const std::string& kind : {what, what + ", precise"}) {
    int frames = 0, outside = 0;
    for (const Comparison& c : report.comparisons) {
      if (c.what != kind) continue;
      ++frames;
      outside += !within_bound(c);
    }
    ASSERT_EQ(frames, report.frames) << kind;
    if (kind != what) {
      EXPECT_EQ(outside, 0) << kind << ": owed identical";
    } else {
      EXPECT_GT(outside, 0) << kind << " now passes its bound: " << fixed;
    }
  }
}

// A known failure, kept in the suite so that it fails the day it starts passing (then move the
// scene up into tests/data/gensuite/ and the exception in docs/scene-format.md goes): seed 2015
// shrunk, a tilted plane and a sphere at x, z = 33136 with "origin": "world", whose texture bake
// and code bake are other shapes of the same code and break the shape bound there (5.2% of pixels
// over 2/255 at 80x60; bench/results/gensuite.md, session 11). With `precise` they are identical.
TEST(KnownFailure, Seed2015TextureVsCodeBreaksTheShapeBound) {
  expect_known_failure("seed2015-texture-vs-code.json", "texture vs code (raw)", 80, 60,
                       "seed 2015 is fixed; move it to tests/data/gensuite/ and drop the "
                       "exception in docs/scene-format.md");
}

// Another, found by session 16's sweep: seed 629 shrunk to 3 objects, the camera inside glass
// far from the origin. The BVH against the flat loops is within the shape bound's share (1.67%
// of pixels over 2/255, max 5/255) but changes 62% of the pixels at all, past the bound's half
// (kShapeChangedShare), so it fails the clause that fails a frame off everywhere. Every ray goes
// through the glass at large coordinates, where the driver's fused multiply-adds, which differ
// by the code's shape, move many pixels one step. With `precise` the two are identical.
TEST(KnownFailure, Seed629BvhVsFlatInGlassChangesMostPixels) {
  expect_known_failure("seed629-bvh-vs-flat-camera-in-glass.json", "bvh vs flat (raw)", 0, 0,
                       "seed 629 is fixed; move it to tests/data/gensuite/ with its row in the "
                       "README there, and drop its sentence in docs/fidelity.md");
}

// The rotation of the other --opt levels reaches every target at every level within the seeds
// that both builds run.
TEST(Generator, FirstSeedsHoldEveryTargetAtEveryLevel) {
  EXPECT_EQ(other_level_jobs().size(), (all_opt_levels().size() - 1) * all_targets().size());
  EXPECT_GE(static_cast<std::size_t>(kFirstSeeds), other_level_jobs().size());
}

// The shape bound passes what was measured and fails a frame that differs on every pixel, by
// however little (before, one 4/255 off everywhere passed).
TEST(Bounds, AFrameThatDiffersOnEveryPixelFailsTheShapeBound) {
  Comparison c;
  c.owed = Owed::DriverShape;
  c.diff.max_diff = 3;
  c.diff.share_over = 0.0242;  // bvh-planet-mirror-torus.json, as measured
  c.share_changed = 0.2758;
  EXPECT_TRUE(within_bound(c));
  for (int max_diff : {1, 4}) {
    c.diff.max_diff = max_diff;
    c.diff.share_over = max_diff > 2 ? 1.0 : 0.0;
    c.share_changed = 1.0;
    EXPECT_FALSE(within_bound(c)) << "every pixel " << max_diff << "/255 off";
  }
  c.diff.max_diff = 99;
  c.diff.share_over = 0.0142;  // bvh-camera-in-glass.json
  c.share_changed = 0.1217;
  EXPECT_TRUE(within_bound(c));
  c.diff.share_over = 0.021;
  EXPECT_FALSE(within_bound(c));
}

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
