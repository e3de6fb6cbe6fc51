#include "scene/textures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace sb {
namespace {

constexpr std::array<TextureKind, 7> kAllKinds = {
    TextureKind::Earth, TextureKind::EarthNormal, TextureKind::Moon,   TextureKind::MoonNormal,
    TextureKind::Sky,   TextureKind::Checker,     TextureKind::Marble,
};

const std::uint8_t* pixel(const Image& image, int x, int y) {
  return &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
}

// Mean absolute RGB difference between two columns (or, with rows = true, two rows).
double mean_line_diff(const Image& image, int a, int b, bool rows = false) {
  const int n = rows ? image.width : image.height;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const std::uint8_t* pa = rows ? pixel(image, i, a) : pixel(image, a, i);
    const std::uint8_t* pb = rows ? pixel(image, i, b) : pixel(image, b, i);
    for (int c = 0; c < 3; ++c) sum += std::abs(pa[c] - pb[c]);
  }
  return sum / (n * 3);
}

TEST(TextureNames, RoundTrip) {
  for (TextureKind kind : kAllKinds) {
    EXPECT_EQ(texture_kind_from_name(texture_kind_name(kind)), kind) << texture_kind_name(kind);
  }
  EXPECT_EQ(texture_kind_from_name("earth_normal"), TextureKind::EarthNormal);
  EXPECT_FALSE(texture_kind_from_name("Earth").has_value());
  EXPECT_FALSE(texture_kind_from_name("").has_value());
}

TEST(Textures, DeterministicAndRightSize) {
  for (TextureKind kind : kAllKinds) {
    const Image a = generate_texture(kind, 96, 48);
    const Image b = generate_texture(kind, 96, 48);
    EXPECT_EQ(a.width, 96) << texture_kind_name(kind);
    EXPECT_EQ(a.height, 48) << texture_kind_name(kind);
    ASSERT_EQ(a.rgba.size(), 96u * 48 * 4) << texture_kind_name(kind);
    EXPECT_EQ(a.rgba, b.rgba) << texture_kind_name(kind);
    for (std::size_t i = 3; i < a.rgba.size(); i += 4) ASSERT_EQ(a.rgba[i], 255);
  }
}

TEST(Textures, NonPositiveSizeGivesEmptyImage) {
  const Image image = generate_texture(TextureKind::Earth, 0, 10);
  EXPECT_EQ(image.width, 0);
  EXPECT_EQ(image.height, 0);
  EXPECT_TRUE(image.rgba.empty());
  EXPECT_TRUE(generate_texture(TextureKind::Sky, 10, -1).rgba.empty());
}

TEST(Textures, NormalMapsDecodeToOutwardUnitVectors) {
  for (TextureKind kind : {TextureKind::EarthNormal, TextureKind::MoonNormal}) {
    const Image image = generate_texture(kind, 256, 128);
    int tilted = 0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
      const double x = image.rgba[i] / 255.0 * 2 - 1;
      const double y = image.rgba[i + 1] / 255.0 * 2 - 1;
      const double z = image.rgba[i + 2] / 255.0 * 2 - 1;
      ASSERT_NEAR(std::sqrt(x * x + y * y + z * z), 1.0, 0.02) << texture_kind_name(kind);
      ASSERT_GT(z, 0.2) << texture_kind_name(kind);
      if (z < 0.98) ++tilted;
    }
    EXPECT_GT(tilted, 100) << texture_kind_name(kind) << " has almost no relief";
  }
}

TEST(Textures, EarthHasOceanAndLand) {
  const Image image = generate_texture(TextureKind::Earth, 256, 128);
  int ocean = 0;
  int land = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const int r = image.rgba[i];
    const int g = image.rgba[i + 1];
    const int b = image.rgba[i + 2];
    if (b > r + 20 && b > g + 10) ++ocean;
    if (g > b + 10 || r > b + 25) ++land;  // green forest or brown/tan desert
  }
  const int pixels = image.width * image.height;
  EXPECT_GT(ocean, pixels * 3 / 10);
  EXPECT_GT(land, pixels / 10);
}

// Column 0 and column width-1 are neighbours on the sphere, so they should differ no more than
// any other pair of neighbouring columns does.
TEST(Textures, EquirectangularMapsWrapInU) {
  for (TextureKind kind : {TextureKind::Earth, TextureKind::EarthNormal, TextureKind::Moon,
                           TextureKind::MoonNormal, TextureKind::Sky}) {
    const Image image = generate_texture(kind, 512, 256);
    const double seam = mean_line_diff(image, 0, image.width - 1);
    const double inside = mean_line_diff(image, image.width / 2, image.width / 2 + 1);
    EXPECT_LT(seam, 2 * inside + 2) << texture_kind_name(kind);
    EXPECT_LT(seam, 10) << texture_kind_name(kind);
  }
}

// Repeating the tile puts the last column next to the first (and the last row above the first);
// that seam must look like any other pair of neighbouring lines, tile edges of the checker
// included.
double max_neighbour_diff(const Image& image, bool rows) {
  double worst = 0;
  const int n = rows ? image.height : image.width;
  for (int i = 0; i + 1 < n; ++i) worst = std::max(worst, mean_line_diff(image, i, i + 1, rows));
  return worst;
}

TEST(Textures, FlatTexturesTileBothWays) {
  for (TextureKind kind : {TextureKind::Checker, TextureKind::Marble}) {
    const Image image = generate_texture(kind, 256, 128);
    const double seam_u = mean_line_diff(image, 0, image.width - 1);
    const double seam_v = mean_line_diff(image, 0, image.height - 1, true);
    EXPECT_LE(seam_u, max_neighbour_diff(image, false) + 3) << texture_kind_name(kind);
    EXPECT_LE(seam_v, max_neighbour_diff(image, true) + 3) << texture_kind_name(kind);
  }
  // Marble has no hard edges, so its seams must be close to a typical neighbouring pair.
  const Image marble = generate_texture(TextureKind::Marble, 256, 128);
  EXPECT_LT(mean_line_diff(marble, 0, marble.width - 1), 2 * mean_line_diff(marble, 100, 101) + 4);
  EXPECT_LT(mean_line_diff(marble, 0, marble.height - 1, true),
            2 * mean_line_diff(marble, 60, 61, true) + 4);
}

TEST(Textures, MoonIsGrey) {
  const Image image = generate_texture(TextureKind::Moon, 128, 64);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    ASSERT_LE(std::abs(image.rgba[i] - image.rgba[i + 2]), 20);
    ASSERT_GT(image.rgba[i], 40);
  }
}

TEST(Textures, SkyIsDarkWithStars) {
  const Image image = generate_texture(TextureKind::Sky, 512, 256);
  int dark = 0;
  int bright = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const int peak = std::max({image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]});
    if (peak < 40) ++dark;
    if (peak > 150) ++bright;
  }
  const int pixels = image.width * image.height;
  EXPECT_GT(dark, pixels * 8 / 10);
  EXPECT_GT(bright, 200);
}

TEST(EquirectangularMapping, MatchesTheDocumentedFormulas) {
  const TexCoord north = direction_to_uv({0, 1, 0});
  EXPECT_NEAR(north.v, 0.0, 1e-12);
  const TexCoord plus_x = direction_to_uv({1, 0, 0});
  EXPECT_NEAR(plus_x.u, 0.5, 1e-12);
  EXPECT_NEAR(plus_x.v, 0.5, 1e-12);
  const TexCoord plus_z = direction_to_uv({0, 0, 1});
  EXPECT_NEAR(plus_z.u, 0.75, 1e-12);
  for (double u : {0.1, 0.37, 0.5, 0.9}) {
    for (double v : {0.05, 0.5, 0.8}) {
      const TexCoord back = direction_to_uv(uv_to_direction({u, v}));
      EXPECT_NEAR(back.u, u, 1e-12);
      EXPECT_NEAR(back.v, v, 1e-12);
    }
  }
}

}  // namespace
}  // namespace sb
