// Golden images: the baked lite and pro scenes, rendered under OSMesa (llvmpipe) from their
// "front" view at 160x120, must match tests/golden/images/NAME_front_160x120.png exactly: a
// maximum difference of 0 in every channel (llvmpipe is deterministic for one Mesa version, the
// one Debian 12 ships).
//
// To accept a change on purpose, run the test binary with SB_UPDATE_GOLDEN=1:
//   SB_UPDATE_GOLDEN=1 build/tests/shaderbake_tests --gtest_filter='*GoldenImage*'
// An update is only written when the new image is within 35 dB of the float64 reference of the
// same view (the bound the equivalence test holds every variant to), so it cannot bless a
// broken render. On a mismatch the actual image and an amplified difference
// image are written to the temporary directory and named in the failure message.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/image.h"
#include "pipeline/bake.h"
#include "reference/reference.h"
#include "render/render.h"
#include "scene/scene.h"
#include "support/golden_util.h"
#include "support/temp_dir.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = SB_SOURCE_DIR;
const fs::path kGoldenDir = kSourceDir / "tests" / "golden" / "images";
constexpr int kWidth = 160;
constexpr int kHeight = 120;
constexpr double kMinReferencePsnr = 35.0;  // dB, for an update

using golden::update_requested;

class GoldenImageTest : public ::testing::TestWithParam<const char*> {};

TEST_P(GoldenImageTest, FrontViewMatchesGolden) {
  const std::string name = GetParam();
  Diagnostics diags;
  auto scene = load_scene(kSourceDir / "variants" / (name + ".json"), diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  auto baked = bake_scene(*scene, BakeOptions{kSourceDir / "shaders_src"}, diags);
  ASSERT_TRUE(baked) << format_diagnostics(diags);
  const CameraView* front = scene->find_view("front");
  ASSERT_NE(front, nullptr);

  RenderRequest request;
  request.scene = &*scene;
  request.vertex = baked->vertex;
  request.fragment = baked->fragment;
  request.width = kWidth;
  request.height = kHeight;
  request.view = *front;
  request.time = 0.0;
  auto result = render_osmesa(request, diags);
  ASSERT_TRUE(result) << format_diagnostics(diags);
  const Image& actual = result->image;
  ASSERT_EQ(actual.rgba.size(), static_cast<std::size_t>(kWidth) * kHeight * 4);

  const std::string file =
      name + "_front_" + std::to_string(kWidth) + "x" + std::to_string(kHeight) + ".png";
  const fs::path golden_path = kGoldenDir / file;
  std::string error;
  if (update_requested()) {
    ReferenceRequest ref;
    ref.scene = &*scene;
    ref.view = *front;
    ref.width = kWidth;
    ref.height = kHeight;
    auto truth = render_reference(ref, diags);
    ASSERT_TRUE(truth) << format_diagnostics(diags);
    auto against = compare_images(truth->image, actual, 1, &error);
    ASSERT_TRUE(against) << error;
    ASSERT_GE(against->psnr, kMinReferencePsnr)
        << "not updated: the new image is far from the float64 reference: "
        << format_diff(*against);
    fs::create_directories(kGoldenDir);
    ASSERT_TRUE(write_png_atomic(golden_path, actual, &error)) << error;
    std::cout << "[ UPDATED  ] " << golden_path.string() << " (" << result->gl_version << ")\n";
    return;
  }
  auto golden = read_png(golden_path, &error);
  ASSERT_TRUE(golden) << error << "\n(run the tests with SB_UPDATE_GOLDEN=1 to create it)";
  auto diff = compare_images(*golden, actual, 1, &error);
  if (diff && diff->max_diff == 0) return;

  const fs::path out_dir = sb::test::fresh_temp_dir("shaderbake_golden_images");
  const fs::path actual_path = out_dir / (name + "_front_actual.png");
  const fs::path diff_path = out_dir / (name + "_front_diff.png");
  std::string write_error;
  bool wrote = write_png_atomic(actual_path, actual, &write_error) &&
               write_png_atomic(diff_path, diff_image(*golden, actual), &write_error);
  ADD_FAILURE() << name << " front view differs from " << golden_path << ": "
                << (diff ? format_diff(*diff) : error) << " (allowed: none)\n"
                << (wrote
                        ? "  actual: " + actual_path.string() + "\n  diff:   " + diff_path.string()
                        : "  could not write the actual and diff images: " + write_error)
                << "\n  (renderer: " << result->gl_version
                << "; if the change is intended, rerun with SB_UPDATE_GOLDEN=1)";
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenImageTest, ::testing::Values("lite", "pro"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace sb
