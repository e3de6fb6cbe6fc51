// Golden outputs: the eight shipped variants (lite and pro x four targets), and four flavours
// they do not cover (a BVH in code, a data texture, mediump, minified), must compile to
// tests/golden/variants/NAME.frag and NAME.vert byte for byte, so that any change in what users
// ship is seen in review.
//
// To accept a change on purpose:
//   SB_UPDATE_GOLDEN=1 build/tests/shaderbake_tests --gtest_filter='GoldenVariants*'
// An update compiles with full validation (glslang under the target's rules, Mesa through
// OSMesa, and EGL GLES for the ES targets) and writes nothing unless that passes; the goldens
// themselves are re-validated by glslang in every run.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <tuple>

#include "build/variant.h"
#include "core/fsutil.h"
#include "pipeline/pipeline.h"
#include "pipeline/target.h"
#include "scene/scene.h"
#include "support/golden_util.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = SB_SOURCE_DIR;
const fs::path kGoldenDir = kSourceDir / "tests" / "golden" / "variants";

using Param = std::tuple<const char*, Target>;

std::string variant_name(const Param& p) {
  return variant_name(std::get<0>(p), std::get<1>(p));
}

class GoldenVariantsTest : public ::testing::TestWithParam<Param> {};

// The variant `name` of `scene` compiled with `options` against its goldens NAME.frag and
// NAME.vert (or, with SB_UPDATE_GOLDEN=1, validated in full and written).
void expect_matches_golden(const std::string& name, const Scene& scene, CompileOptions options) {
  Diagnostics diags;
  options.shader_dir = kSourceDir / "shaders_src";
  // The comparison needs no driver; an update is validated in full before it is written.
  options.validation.driver = golden::update_requested();
  auto v = compile_variant(scene, options, diags);
  ASSERT_TRUE(v) << format_diagnostics(diags);

  const std::pair<const char*, const std::string*> files[] = {{".frag", &v->fragment},
                                                              {".vert", &v->vertex}};
  for (const auto& [ext, text] : files) {
    const fs::path golden = kGoldenDir / (name + ext);
    std::string error;
    if (golden::update_requested()) {
      fs::create_directories(kGoldenDir);
      ASSERT_TRUE(write_file_atomic(golden, *text, &error)) << error;
      std::cout << "[ UPDATED  ] " << golden.string() << "\n";
      continue;
    }
    auto expected = read_file(golden, &error);
    ASSERT_TRUE(expected) << error << "\n(run the tests with SB_UPDATE_GOLDEN=1 to create it)";
    if (*expected != *text) {
      ADD_FAILURE() << name << ext << " differs from " << golden
                    << "; if the change is intended, rerun with SB_UPDATE_GOLDEN=1.\n"
                    << golden::unified_diff(*expected, *text, golden.string(), name + ext);
    }
  }
}

TEST_P(GoldenVariantsTest, MatchesGolden) {
  Diagnostics diags;
  auto scene =
      load_scene(kSourceDir / "variants" / (std::string(std::get<0>(GetParam())) + ".json"), diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  CompileOptions options;
  options.target = std::get<1>(GetParam());
  expect_matches_golden(variant_name(GetParam()), *scene, options);
}

// What is checked in must itself be legal for its target, whatever produced it.
TEST_P(GoldenVariantsTest, GoldenPassesTheTargetsRules) {
  const std::string name = variant_name(GetParam());
  std::string error;
  auto frag = read_file(kGoldenDir / (name + ".frag"), &error);
  auto vert = read_file(kGoldenDir / (name + ".vert"), &error);
  ASSERT_TRUE(frag && vert) << error;
  Diagnostics diags;
  EXPECT_TRUE(validate_with_glslang(*vert, *frag, std::get<1>(GetParam()), diags))
      << format_diagnostics(diags);
}

// The shapes of output the shipped eight do not have: the hierarchy in code (pro with
// "acceleration": "bvh"), a data texture (tests/web/scenes/grid.json), mediump only (--precision
// mediump) and minified (--minify).
struct Flavour {
  const char* name;   // the golden's name
  const char* scene;  // relative to the source directory
  Target target;
  bool bvh, mediump, minify;
};
const Flavour kFlavours[] = {
    {"pro-bvh-glsl330", "variants/pro.json", Target::Glsl330, true, false, false},
    {"grid-glsl300es", "tests/web/scenes/grid.json", Target::Glsl300es, false, false, false},
    {"lite-glsl100es-mediump", "variants/lite.json", Target::Glsl100es, false, true, false},
    {"lite-glsl330-min", "variants/lite.json", Target::Glsl330, false, false, true},
};

class GoldenFlavoursTest : public ::testing::TestWithParam<Flavour> {};

TEST_P(GoldenFlavoursTest, MatchesGolden) {
  const Flavour& f = GetParam();
  Diagnostics diags;
  auto scene = load_scene(kSourceDir / f.scene, diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  if (f.bvh) scene->acceleration.value = Acceleration::Bvh;
  CompileOptions options;
  options.target = f.target;
  options.force_mediump = f.mediump;
  options.minify = f.minify;
  expect_matches_golden(f.name, *scene, options);
}

TEST_P(GoldenFlavoursTest, GoldenPassesTheTargetsRules) {
  const Flavour& f = GetParam();
  std::string error;
  auto frag = read_file(kGoldenDir / (std::string(f.name) + ".frag"), &error);
  auto vert = read_file(kGoldenDir / (std::string(f.name) + ".vert"), &error);
  ASSERT_TRUE(frag && vert) << error;
  Diagnostics diags;
  EXPECT_TRUE(validate_with_glslang(*vert, *frag, f.target, diags)) << format_diagnostics(diags);
}

INSTANTIATE_TEST_SUITE_P(Flavours, GoldenFlavoursTest, ::testing::ValuesIn(kFlavours),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

INSTANTIATE_TEST_SUITE_P(Shipped, GoldenVariantsTest,
                         ::testing::Combine(::testing::Values("lite", "pro"),
                                            ::testing::ValuesIn(all_targets())),
                         [](const auto& info) {
                           std::string n = variant_name(info.param);
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

}  // namespace
}  // namespace sb
