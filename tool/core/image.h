// 8-bit RGBA images: PNG input/output and comparison for golden-image tests.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runtime/limits.h"

namespace sb {

// 8-bit RGBA, tightly packed, row 0 is the TOP row (the order PNG files and stb use).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

// A float RGBA texture that holds the baked scene's tables (geometry "texture"): the shader
// reads texel i at ((i mod width) + 0.5, (i div width) + 0.5), nearest, no mipmaps. Row 0 first.
struct DataTexture {
  std::string uniform;  // the sampler in the shader, "sb_data"; empty: the scene has none
  int unit = 0;         // the texture unit, after the scene's own textures
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  // width * height * 4
  bool empty() const { return uniform.empty(); }
};

// The floats as the file holds them: little-endian, row 0 first (what GL and WebGL upload).
std::string data_texture_bytes(const std::vector<float>& rgba);
// The inverse; false when the size is not a whole number of floats.
bool data_texture_floats(const std::string& bytes, std::vector<float>* rgba);

// Writes a PNG atomically: to a temporary file in the same directory, then
// std::filesystem::rename, so readers never see a half-written file. On failure returns false,
// sets *error (when error is not null), and leaves no file behind.
bool write_png_atomic(const std::filesystem::path& path, const Image& image, std::string* error);

// Reads a PNG (or any format stb_image understands). Always returns 4 channels; images with
// fewer channels are expanded (grey to RGB, alpha 255). On failure returns std::nullopt and sets
// *error (when error is not null).
std::optional<Image> read_png(const std::filesystem::path& path, std::string* error);
// The same from the file's bytes (the fuzz target's entry point).
std::optional<Image> decode_png(const std::string& bytes, std::string* error);

struct ImageDiff {
  std::int64_t pixels = 0;
  double rmse = 0;   // over RGB, in 0..255 units
  double psnr = 0;   // dB, +infinity when identical
  int max_diff = 0;  // max abs per-channel difference, 0..255
  int threshold = 1;
  std::int64_t pixels_over = 0;  // pixels with any RGB channel differing by more than threshold
  double share_over = 0;         // pixels_over / pixels (0 for empty images)
};

// Compares RGB channels (alpha ignored, since renders may differ there without any visible
// change). Sizes must match: returns std::nullopt and sets *error otherwise.
std::optional<ImageDiff> compare_images(const Image& a, const Image& b, int threshold,
                                        std::string* error);

// |a-b| per channel amplified x8, clamped, alpha 255; for humans to see where images differ.
// The result has the larger of both sizes; pixels that only one image has are magenta.
Image diff_image(const Image& a, const Image& b);

// One line, e.g. "rmse 0.123 psnr 58.2 dB max 3 over(>1) 0.0124% (12 of 97,000 px)".
std::string format_diff(const ImageDiff& d);

}  // namespace sb
