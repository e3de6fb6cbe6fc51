// Golden outputs: the eight shipped variants (lite and pro x four targets) must compile to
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
  return std::string(std::get<0>(p)) + "-" + target_info(std::get<1>(p)).name;
}

class GoldenVariantsTest : public ::testing::TestWithParam<Param> {};

TEST_P(GoldenVariantsTest, MatchesGolden) {
  const std::string name = variant_name(GetParam());
  Diagnostics diags;
  auto scene =
      load_scene(kSourceDir / "variants" / (std::string(std::get<0>(GetParam())) + ".json"), diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  CompileOptions options;
  options.target = std::get<1>(GetParam());
  options.shader_dir = kSourceDir / "shaders_src";
  // The comparison needs no driver; an update is validated in full before it is written.
  options.validation.driver = golden::update_requested();
  auto v = compile_variant(*scene, options, diags);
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
