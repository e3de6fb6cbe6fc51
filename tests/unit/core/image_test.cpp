#include "core/image.h"

#include <gtest/gtest.h>
#include <stb_image_write.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/fsutil.h"
#include "scene/textures.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

Image make_image(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.rgba.push_back(static_cast<std::uint8_t>(x * 37 + y));
      image.rgba.push_back(static_cast<std::uint8_t>(y * 53 + x * 3));
      image.rgba.push_back(static_cast<std::uint8_t>((x ^ y) * 11));
      image.rgba.push_back(static_cast<std::uint8_t>(255 - x - y));
    }
  }
  return image;
}

Image solid(int width, int height, std::uint8_t value) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(static_cast<std::size_t>(width) * height * 4, value);
  return image;
}

std::uint8_t* pixel(Image* image, int x, int y) {
  return &image->rgba[(static_cast<std::size_t>(y) * image->width + x) * 4];
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  return names;
}

// Each test gets its own empty directory, so leftover temporary files are easy to spot.
class ImageFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("sb_image_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path dir_;
};

TEST_F(ImageFileTest, RoundTripsThroughPng) {
  const Image original = make_image(7, 5);
  std::string error;
  ASSERT_TRUE(write_png_atomic(dir_ / "a.png", original, &error)) << error;
  const std::optional<Image> read = read_png(dir_ / "a.png", &error);
  ASSERT_TRUE(read.has_value()) << error;
  EXPECT_EQ(read->width, 7);
  EXPECT_EQ(read->height, 5);
  EXPECT_EQ(read->rgba, original.rgba);
}

// The textures the build ships are written by the same encoder (libpng): every kind reads back
// with the very pixels it was generated with, alpha included.
TEST_F(ImageFileTest, GeneratedTexturesRoundTripExactly) {
  for (TextureKind kind :
       {TextureKind::Earth, TextureKind::EarthNormal, TextureKind::Moon, TextureKind::MoonNormal,
        TextureKind::Sky, TextureKind::Checker, TextureKind::Marble}) {
    const Image original = generate_texture(kind, 128, 64);
    const fs::path file = dir_ / (std::string(texture_kind_name(kind)) + ".png");
    std::string error;
    ASSERT_TRUE(write_png_atomic(file, original, &error)) << error;
    const std::optional<Image> read = read_png(file, &error);
    ASSERT_TRUE(read.has_value()) << error;
    EXPECT_EQ(read->rgba, original.rgba) << texture_kind_name(kind);
  }
}

TEST_F(ImageFileTest, AtomicWriteLeavesOnlyTheTarget) {
  std::string error;
  ASSERT_TRUE(write_png_atomic(dir_ / "a.png", make_image(4, 4), &error)) << error;
  ASSERT_TRUE(write_png_atomic(dir_ / "a.png", solid(3, 2, 9), &error)) << error;
  EXPECT_EQ(files_in(dir_), std::vector<std::string>{"a.png"});
  const std::optional<Image> read = read_png(dir_ / "a.png", &error);
  ASSERT_TRUE(read.has_value()) << error;
  EXPECT_EQ(read->width, 3);  // the second write replaced the first
  EXPECT_EQ(read->rgba, solid(3, 2, 9).rgba);
}

TEST_F(ImageFileTest, WriteIntoMissingDirectoryFailsCleanly) {
  const fs::path target = dir_ / "missing" / "a.png";
  std::string error;
  EXPECT_FALSE(write_png_atomic(target, make_image(4, 4), &error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
  EXPECT_TRUE(files_in(dir_).empty());
}

TEST_F(ImageFileTest, WriteRejectsMalformedImages) {
  Image bad = make_image(4, 4);
  bad.rgba.pop_back();
  std::string error;
  EXPECT_FALSE(write_png_atomic(dir_ / "a.png", bad, &error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(write_png_atomic(dir_ / "b.png", Image{}, &error));
  EXPECT_TRUE(files_in(dir_).empty());
}

TEST_F(ImageFileTest, ReadMissingFileFails) {
  std::string error;
  EXPECT_FALSE(read_png(dir_ / "nope.png", &error).has_value());
  EXPECT_NE(error.find("nope.png"), std::string::npos);
  EXPECT_FALSE(read_png(dir_ / "nope.png", nullptr).has_value());  // null error is allowed
}

TEST_F(ImageFileTest, ReadExpandsGreyToRgba) {
  const std::uint8_t grey[6] = {0, 50, 100, 150, 200, 250};
  const std::string path = (dir_ / "grey.png").string();
  ASSERT_NE(stbi_write_png(path.c_str(), 3, 2, 1, grey, 3), 0);
  std::string error;
  const std::optional<Image> read = read_png(path, &error);
  ASSERT_TRUE(read.has_value()) << error;
  ASSERT_EQ(read->rgba.size(), 6u * 4);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(read->rgba[i * 4 + 0], grey[i]);
    EXPECT_EQ(read->rgba[i * 4 + 2], grey[i]);
    EXPECT_EQ(read->rgba[i * 4 + 3], 255);
  }
}

// A chunk that claims more bytes than the file has is refused before stb allocates for it
// (a 45-byte PNG whose IDAT claimed 2 GB allocated 2 GB); a valid file with every chunk in
// place still decodes, and one cut inside a chunk is refused by name.
TEST_F(ImageFileTest, AChunkLongerThanTheFileIsRefusedBeforeDecoding) {
  const std::uint8_t grey[6] = {0, 50, 100, 150, 200, 250};
  const std::string path = (dir_ / "grey.png").string();
  ASSERT_NE(stbi_write_png(path.c_str(), 3, 2, 1, grey, 3), 0);
  std::string error;
  const auto bytes = read_file(path, &error);
  ASSERT_TRUE(bytes) << error;
  ASSERT_TRUE(decode_png(*bytes, &error)) << error;
  // The IDAT's length field (after the signature, IHDR's 25 bytes) set to 0x7e00000c.
  std::string huge = *bytes;
  ASSERT_EQ(huge.substr(37, 4), "IDAT");
  huge.replace(33, 4, std::string("\x7e\x00\x00\x0c", 4));
  EXPECT_FALSE(decode_png(huge, &error));
  EXPECT_NE(error.find("PNG chunk \"IDAT\" at byte 33 claims 2113929228 bytes"), std::string::npos)
      << error;
  EXPECT_FALSE(decode_png(bytes->substr(0, 45), &error));
  EXPECT_NE(error.find("\"IDAT\""), std::string::npos) << error;
  // Not a PNG: stb would read these 17 bytes as a 14.8-million-pixel TGA (fuzz_png).
  const std::string tga("\x89\x00\x02\x63\x00\x00\x00\x00\x00\x45\x68\xdd\x0f\x0f\x0f\x0f\x0f", 17);
  EXPECT_FALSE(decode_png(tga, &error));
  EXPECT_NE(error.find("not a PNG file"), std::string::npos) << error;
}

TEST(CompareImages, IdenticalImagesMatchExactly) {
  const Image a = make_image(9, 6);
  std::string error;
  const std::optional<ImageDiff> d = compare_images(a, a, 1, &error);
  ASSERT_TRUE(d.has_value()) << error;
  EXPECT_EQ(d->pixels, 54);
  EXPECT_EQ(d->max_diff, 0);
  EXPECT_EQ(d->pixels_over, 0);
  EXPECT_EQ(d->share_over, 0.0);
  EXPECT_EQ(d->rmse, 0.0);
  EXPECT_EQ(d->psnr, std::numeric_limits<double>::infinity());
}

TEST(CompareImages, OnePixelDifference) {
  const Image a = solid(10, 10, 100);
  Image b = a;
  pixel(&b, 3, 4)[0] = 130;  // one channel of one pixel off by 30
  std::string error;
  const std::optional<ImageDiff> d = compare_images(a, b, 1, &error);
  ASSERT_TRUE(d.has_value()) << error;
  // 30^2 summed over 100 pixels x 3 channels: mse = 900 / 300 = 3.
  EXPECT_NEAR(d->rmse, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(d->psnr, 20 * std::log10(255 / std::sqrt(3.0)), 1e-9);
  EXPECT_EQ(d->max_diff, 30);
  EXPECT_EQ(d->threshold, 1);
  EXPECT_EQ(d->pixels_over, 1);
  EXPECT_DOUBLE_EQ(d->share_over, 0.01);
  // The threshold is exclusive: a difference equal to it does not count, one step more does.
  EXPECT_EQ(compare_images(a, b, 30, &error)->pixels_over, 0);
  EXPECT_EQ(compare_images(a, b, 29, &error)->pixels_over, 1);
}

TEST(CompareImages, IgnoresAlpha) {
  const Image a = solid(4, 4, 80);
  Image b = a;
  pixel(&b, 1, 1)[3] = 0;
  const std::optional<ImageDiff> d = compare_images(a, b, 0, nullptr);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->max_diff, 0);
  EXPECT_EQ(d->pixels_over, 0);
}

TEST(CompareImages, SizeMismatchIsAnError) {
  std::string error;
  EXPECT_FALSE(compare_images(solid(4, 4, 0), solid(4, 5, 0), 1, &error).has_value());
  EXPECT_NE(error.find("4x4"), std::string::npos);
  EXPECT_NE(error.find("4x5"), std::string::npos);
}

TEST(DiffImage, AmplifiesAndClamps) {
  const Image a = solid(3, 1, 100);
  Image b = a;
  pixel(&b, 0, 0)[1] = 110;  // 10 * 8 = 80
  pixel(&b, 1, 0)[2] = 0;    // 100 * 8 clamps to 255
  pixel(&b, 2, 0)[3] = 7;    // alpha is not compared
  const Image d = diff_image(a, b);
  ASSERT_EQ(d.width, 3);
  ASSERT_EQ(d.height, 1);
  const std::vector<std::uint8_t> expected = {0, 80, 0, 255, 0, 0, 255, 255, 0, 0, 0, 255};
  EXPECT_EQ(d.rgba, expected);
}

TEST(DiffImage, MarksPixelsOnlyOneImageHas) {
  const Image d = diff_image(solid(1, 1, 5), solid(2, 1, 5));
  ASSERT_EQ(d.width, 2);
  const std::vector<std::uint8_t> expected = {0, 0, 0, 255, 255, 0, 255, 255};
  EXPECT_EQ(d.rgba, expected);
}

TEST(FormatDiff, OneLineSummary) {
  ImageDiff d;
  d.pixels = 97000;
  d.pixels_over = 12;
  d.share_over = 12.0 / 97000;
  d.rmse = 0.1234;
  d.psnr = 58.24;
  d.max_diff = 3;
  d.threshold = 1;
  EXPECT_EQ(format_diff(d), "rmse 0.123 psnr 58.2 dB max 3 over(>1) 0.0124% (12 of 97,000 px)");
}

TEST(FormatDiff, IdenticalAndLargeCounts) {
  ImageDiff d;
  d.pixels = 1234567;
  d.psnr = std::numeric_limits<double>::infinity();
  d.threshold = 2;
  EXPECT_EQ(format_diff(d), "rmse 0.000 psnr inf dB max 0 over(>2) 0.0000% (0 of 1,234,567 px)");
}

}  // namespace
}  // namespace sb
