// Golden baked sources: baking lite and pro must give tests/golden/bake/NAME.frag byte for byte.
//
// To accept a change on purpose, run the test binary with SB_UPDATE_GOLDEN=1:
//   SB_UPDATE_GOLDEN=1 build/tests/shaderbake_tests --gtest_filter='GoldenBake*'
// The golden is only rewritten after the new text compiles with glslangValidator, so an update
// can never bless a shader that does not compile.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/fsutil.h"
#include "pipeline/bake.h"
#include "scene/scene.h"
#include "support/golden_util.h"
#include "support/required_tool.h"
#include "support/shipped_bake.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using golden::replace_all;
using golden::unified_diff;
using golden::update_requested;

const fs::path kSourceDir = SB_SOURCE_DIR;
const fs::path kGoldenDir = kSourceDir / "tests" / "golden" / "bake";

fs::path scratch_dir() {
  static std::atomic<int> counter{0};
  fs::path dir =
      fs::temp_directory_path() /
      ("shaderbake_golden_bake_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::create_directories(dir);
  return dir;
}

// Compiles `text` as a fragment shader with glslangValidator (OpenGL SPIR-V semantics).
// Returns false and the log when it does not compile or glslangValidator cannot be run.
bool compiles_with_glslang(const std::string& text, const std::string& name, std::string* log) {
  fs::path dir = scratch_dir();
  fs::path src = dir / (name + ".frag"), spv = dir / (name + ".spv"), out = dir / (name + ".log");
  std::string error;
  if (!write_file_atomic(src, text, &error)) {
    *log = error;
    return false;
  }
  // -o keeps glslangValidator from writing frag.spv into the working directory.
  std::string command = "glslangValidator -G --aml --amb -S frag '" + src.string() + "' -o '" +
                        spv.string() + "' > '" + out.string() + "' 2>&1";
  int rc = std::system(command.c_str());
  *log = read_file(out, &error).value_or(error);
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (rc != 0 && log->empty()) *log = "`" + command + "` failed (is glslangValidator installed?)";
  return rc == 0;
}

class GoldenBakeTest : public ::testing::TestWithParam<const char*> {};

TEST_P(GoldenBakeTest, MatchesGolden) {
  const std::string name = GetParam();
  Diagnostics diags;
  auto shipped = sb_test::bake_shipped(name, diags);
  ASSERT_TRUE(shipped) << format_diagnostics(diags);
  const std::string raw = shipped->baked.fragment.str();

  // The baked text must not depend on where the repository is checked out.
  EXPECT_EQ(raw.find(kSourceDir.string()), std::string::npos)
      << "the baked shader contains the absolute path " << kSourceDir;
  EXPECT_EQ(raw.find(fs::temp_directory_path().string() + "/"), std::string::npos)
      << "the baked shader contains a temporary path";
  const std::string text = replace_all(raw, kSourceDir.string(), "${SB_SOURCE_DIR}");

  const fs::path golden = kGoldenDir / (name + ".frag");
  if (update_requested()) {
    std::string log;
    ASSERT_TRUE(compiles_with_glslang(text, name, &log))
        << "not updating " << golden << ": the new baked shader does not compile:\n"
        << log;
    fs::create_directories(kGoldenDir);
    std::string error;
    ASSERT_TRUE(write_file_atomic(golden, text, &error)) << error;
    std::cout << "[ UPDATED  ] " << golden.string() << "\n";
    return;
  }
  std::string error;
  auto expected = read_file(golden, &error);
  ASSERT_TRUE(expected) << error << "\n(run the tests with SB_UPDATE_GOLDEN=1 to create it)";
  if (*expected != text) {
    ADD_FAILURE() << "the baked " << name << " shader differs from " << golden
                  << "; if the change is intended, rerun with SB_UPDATE_GOLDEN=1.\n"
                  << unified_diff(*expected, text, golden.string(), "baked " + name);
  }
}

TEST_P(GoldenBakeTest, GoldenCompiles) {
  const std::string name = GetParam();
  std::string error;
  auto golden = read_file(kGoldenDir / (name + ".frag"), &error);
  ASSERT_TRUE(golden) << error;
  SB_REQUIRE_TOOL(sb::test::command_succeeds("glslangValidator --version"), "glslangValidator");
  std::string log;
  EXPECT_TRUE(compiles_with_glslang(*golden, name, &log)) << log;
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenBakeTest, ::testing::Values("lite", "pro"),
                         [](const auto& info) { return std::string(info.param); });

TEST(UnifiedDiffTest, ShowsChangedLinesWithContext) {
  const std::string a = "1\n2\n3\n4\n5\n6\n7\n8\n9\n";
  const std::string b = "1\n2\n3\n4\nfive\n6\n7\n8\n9\n";
  EXPECT_EQ(unified_diff(a, b, "a", "b"),
            "--- a\n+++ b\n@@ -2,7 +2,7 @@\n 2\n 3\n 4\n-5\n+five\n 6\n 7\n 8\n");
  EXPECT_EQ(unified_diff(a, a, "a", "b"), "--- a\n+++ b\n");
}

}  // namespace
}  // namespace sb
