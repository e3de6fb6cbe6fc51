// Golden images: the baked lite and pro scenes, rendered under OSMesa (llvmpipe) from their
// "front" view at 160x120, must match tests/golden/images/NAME_front_160x120.png exactly: a
// maximum difference of 0 in every channel (llvmpipe is deterministic for one Mesa version, the
// one Debian 12 ships).
//
// To accept a change on purpose, run the test binary with SB_UPDATE_GOLDEN=1:
//   SB_UPDATE_GOLDEN=1 build/tests/shaderbake_tests --gtest_filter='*GoldenImage*'
// An update is only written when the new image agrees with the float64 reference of the same
// view at the stiff-scene bound and with softpipe's render within its bound, so it cannot bless
// a broken render. On a mismatch the actual image and an amplified difference
// image are written to the temporary directory and named in the failure message.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "core/fsutil.h"
#include "core/image.h"
#include "pipeline/bake.h"
#include "reference/reference.h"
#include "render/render.h"
#include "scene/scene.h"
#include "support/cli_render.h"
#include "support/golden_util.h"
#include "support/render_request.h"
#include "support/shipped_bake.h"
#include "support/temp_dir.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = SB_SOURCE_DIR;
const fs::path kGoldenDir = kSourceDir / "tests" / "golden" / "images";
constexpr int kWidth = 160;
constexpr int kHeight = 120;
// An update must meet, against the float64 reference, the stiff-scene bound of tests/stability
// (scene_stability_test.cpp: at least 40 dB, at most 0.5% of pixels over 2/255), and against
// softpipe the equivalence test's bound (one 8-bit step).
constexpr double kMinReferencePsnr = 40.0;  // dB
constexpr double kMaxReferenceShare = 0.005;
constexpr int kMaxSoftpipeDiff = 1;

using golden::update_requested;

// The front view drawn by the baked shader on OSMesa at kWidth x kHeight.
std::optional<RenderResult> render_front(const sb_test::ShippedBake& shipped,
                                         const CameraView& front, Diagnostics& diags) {
  return render_osmesa(sb_test::render_request(shipped.scene, shipped.baked.vertex,
                                               shipped.baked.fragment, kWidth, kHeight, front),
                       diags);
}

// The first half of an update's check: `actual` is within the stiff-scene bound of the float64
// reference of the same view. *summary gets the comparison.
void expect_near_the_reference(const Scene& scene, const CameraView& front, const Image& actual,
                               std::string* summary) {
  Diagnostics diags;
  ReferenceRequest ref;
  ref.scene = &scene;
  ref.view = front;
  ref.width = kWidth;
  ref.height = kHeight;
  auto truth = render_reference(ref, diags);
  ASSERT_TRUE(truth) << format_diagnostics(diags);
  std::string error;
  auto against = compare_images(truth->image, actual, 2, &error);
  ASSERT_TRUE(against) << error;
  ASSERT_GE(against->psnr, kMinReferencePsnr)
      << "not updated: the new image is far from the float64 reference: " << format_diff(*against);
  ASSERT_LE(against->share_over, kMaxReferenceShare)
      << "not updated: too many pixels off the float64 reference: " << format_diff(*against);
  *summary = format_diff(*against);
}

// The second half: softpipe (another rasteriser and shader compiler, in a child process) draws
// the same baked shader within its bound.
void expect_softpipe_agrees(const std::string& name, const BakedShader& baked, const Image& actual,
                            std::string* summary) {
  const test::ScopedTempDir work("shaderbake_golden_softpipe");
  test::CliFrame f{SB_SHADERBAKE_EXE,
                   "softpipe",
                   work / "v.frag",
                   work / "v.vert",
                   kSourceDir / "variants" / (name + ".json"),
                   kWidth,
                   kHeight,
                   "front",
                   0.0};
  std::string error;
  ASSERT_TRUE(write_file_atomic(f.fragment, baked.fragment.str(), &error)) << error;
  ASSERT_TRUE(write_file_atomic(f.vertex, baked.vertex.str(), &error)) << error;
  auto soft = test::render_with_driver(f, work / "softpipe.png", &error);
  ASSERT_TRUE(soft) << error;
  auto across = compare_images(*soft, actual, 1, &error);
  ASSERT_TRUE(across) << error;
  ASSERT_LE(across->max_diff, kMaxSoftpipeDiff)
      << "not updated: softpipe draws it otherwise: " << format_diff(*across);
  *summary = format_diff(*across);
}

// SB_UPDATE_GOLDEN=1: writes `actual` as the golden once both checks hold.
void update_golden(const std::string& name, const sb_test::ShippedBake& shipped,
                   const CameraView& front, const RenderResult& result,
                   const fs::path& golden_path) {
  std::string against, across;
  ASSERT_NO_FATAL_FAILURE(expect_near_the_reference(shipped.scene, front, result.image, &against));
  ASSERT_NO_FATAL_FAILURE(expect_softpipe_agrees(name, shipped.baked, result.image, &across));
  std::cout << "[ CHECKED  ] against float64: " << against << "; against softpipe: " << across
            << "\n";
  fs::create_directories(kGoldenDir);
  std::string error;
  ASSERT_TRUE(write_png_atomic(golden_path, result.image, &error)) << error;
  std::cout << "[ UPDATED  ] " << golden_path.string() << " (" << result.gl_version << ")\n";
}

// A mismatch: the actual image and an amplified difference image go to a kept temporary
// directory, named in the failure.
void fail_with_images(const std::string& name, const fs::path& golden_path, const Image& golden,
                      const RenderResult& result, const std::optional<ImageDiff>& diff,
                      const std::string& error) {
  const Image& actual = result.image;
  const fs::path out_dir = sb::test::kept_temp_dir("shaderbake_golden_images");
  const fs::path actual_path = out_dir / (name + "_front_actual.png");
  const fs::path diff_path = out_dir / (name + "_front_diff.png");
  std::string write_error;
  bool wrote = write_png_atomic(actual_path, actual, &write_error) &&
               write_png_atomic(diff_path, diff_image(golden, actual), &write_error);
  ADD_FAILURE() << name << " front view differs from " << golden_path << ": "
                << (diff ? format_diff(*diff) : error) << " (allowed: none)\n"
                << (wrote
                        ? "  actual: " + actual_path.string() + "\n  diff:   " + diff_path.string()
                        : "  could not write the actual and diff images: " + write_error)
                << "\n  (renderer: " << result.gl_version
                << "; if the change is intended, rerun with SB_UPDATE_GOLDEN=1)";
}

class GoldenImageTest : public ::testing::TestWithParam<const char*> {};

TEST_P(GoldenImageTest, FrontViewMatchesGolden) {
  const std::string name = GetParam();
  Diagnostics diags;
  auto shipped = sb_test::bake_shipped(name, diags);
  ASSERT_TRUE(shipped) << format_diagnostics(diags);
  const CameraView* front = shipped->scene.find_view("front");
  ASSERT_NE(front, nullptr);
  auto result = render_front(*shipped, *front, diags);
  ASSERT_TRUE(result) << format_diagnostics(diags);
  ASSERT_EQ(result->image.rgba.size(), static_cast<std::size_t>(kWidth) * kHeight * 4);

  const std::string file =
      name + "_front_" + std::to_string(kWidth) + "x" + std::to_string(kHeight) + ".png";
  const fs::path golden_path = kGoldenDir / file;
  if (update_requested()) {
    update_golden(name, *shipped, *front, *result, golden_path);
    return;
  }
  std::string error;
  auto golden = read_png(golden_path, &error);
  ASSERT_TRUE(golden) << error << "\n(run the tests with SB_UPDATE_GOLDEN=1 to create it)";
  auto diff = compare_images(*golden, result->image, 1, &error);
  if (diff && diff->max_diff == 0) return;
  fail_with_images(name, golden_path, *golden, *result, diff, error);
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenImageTest, ::testing::Values("lite", "pro"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace sb
