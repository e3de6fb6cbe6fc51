#include "core/image.h"

#include <stb_image.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <utility>

#include "core/fsutil.h"
#include "runtime/file_output.h"

// The stb implementations live in the system libstb (link -lstb); defining
// STB_IMAGE_IMPLEMENTATION here would duplicate them.

namespace sb {
namespace {

void set_error(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
}

std::size_t pixel_bytes(int width, int height) {
  return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
}

bool is_well_formed(const Image& image) {
  return image.width >= 0 && image.height >= 0 &&
         image.rgba.size() == pixel_bytes(image.width, image.height);
}

// stb takes the row stride as an int, so the width is bounded by that.
bool check_writable(const Image& image, std::string* error) {
  if (image.width <= 0 || image.height <= 0 || image.width > INT_MAX / 4) {
    set_error(error, "cannot write an image of size " + std::to_string(image.width) + "x" +
                         std::to_string(image.height));
    return false;
  }
  if (!is_well_formed(image)) {
    set_error(error, "image has " + std::to_string(image.rgba.size()) + " bytes, expected " +
                         std::to_string(pixel_bytes(image.width, image.height)));
    return false;
  }
  return true;
}

struct StbiFree {
  void operator()(stbi_uc* pixels) const { stbi_image_free(pixels); }
};

int channel_diff(const std::uint8_t* a, const std::uint8_t* b, int channel) {
  return std::abs(static_cast<int>(a[channel]) - static_cast<int>(b[channel]));
}

// Appends rather than inserting: GCC 12 flags std::string::insert here with a bogus -Wrestrict.
std::string group_thousands(std::int64_t value) {
  const std::string digits = std::to_string(value);
  const std::size_t sign = value < 0 ? 1 : 0;
  std::string out = digits.substr(0, sign);
  for (std::size_t i = sign; i < digits.size(); ++i) {
    if (i > sign && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

void diff_pixel(const Image& a, const Image& b, int x, int y, std::uint8_t* out) {
  const bool in_a = x < a.width && y < a.height;
  const bool in_b = x < b.width && y < b.height;
  if (!in_a || !in_b) {
    const std::uint8_t magenta[4] = {255, 0, 255, 255};
    std::copy(magenta, magenta + 4, out);
    return;
  }
  const std::uint8_t* pa = &a.rgba[(static_cast<std::size_t>(y) * a.width + x) * 4];
  const std::uint8_t* pb = &b.rgba[(static_cast<std::size_t>(y) * b.width + x) * 4];
  for (int c = 0; c < 3; ++c) {
    out[c] = static_cast<std::uint8_t>(std::min(255, channel_diff(pa, pb, c) * 8));
  }
  out[3] = 255;
}

}  // namespace

bool write_png_atomic(const std::filesystem::path& path, const Image& image, std::string* error) {
  if (!check_writable(image, error)) return false;
  return sbrt::write_png_atomic(path, image.width, image.height, image.rgba.data(), error);
}

std::optional<Image> decode_png(const std::string& bytes, std::string* error) {
  int width = 0;
  int height = 0;
  int channels_in_file = 0;
  // Refuse before decoding what would not fit in memory: stb trusts the header's size.
  if (!sbrt::check_image_header(bytes, &width, &height, error)) return std::nullopt;
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  std::unique_ptr<stbi_uc, StbiFree> pixels(stbi_load_from_memory(
      data, static_cast<int>(bytes.size()), &width, &height, &channels_in_file, 4));
  if (!pixels) {
    const char* reason = stbi_failure_reason();
    set_error(error, reason ? reason : "unknown error");
    return std::nullopt;
  }
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(pixels.get(), pixels.get() + pixel_bytes(width, height));
  return image;
}

std::optional<Image> read_png(const std::filesystem::path& path, std::string* error) {
  std::string message;
  auto bytes = read_file(path, &message);
  if (!bytes) {
    set_error(error, message);
    return std::nullopt;
  }
  auto image = decode_png(*bytes, &message);
  if (!image) set_error(error, "cannot read " + path.string() + ": " + message);
  return image;
}

std::optional<ImageDiff> compare_images(const Image& a, const Image& b, int threshold,
                                        std::string* error) {
  if (a.width != b.width || a.height != b.height) {
    set_error(error, "image sizes differ: " + std::to_string(a.width) + "x" +
                         std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                         std::to_string(b.height));
    return std::nullopt;
  }
  if (!is_well_formed(a) || !is_well_formed(b)) {
    set_error(error, "image pixel data does not match its size");
    return std::nullopt;
  }
  ImageDiff d;
  d.threshold = threshold;
  d.pixels = static_cast<std::int64_t>(a.width) * a.height;
  double sum_squares = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int pixel_max = 0;
    for (int c = 0; c < 3; ++c) {
      const int diff = channel_diff(&a.rgba[i], &b.rgba[i], c);
      sum_squares += static_cast<double>(diff) * diff;
      pixel_max = std::max(pixel_max, diff);
    }
    d.max_diff = std::max(d.max_diff, pixel_max);
    if (pixel_max > threshold) ++d.pixels_over;
  }
  if (d.pixels > 0) {
    d.rmse = std::sqrt(sum_squares / (static_cast<double>(d.pixels) * 3));
    d.share_over = static_cast<double>(d.pixels_over) / static_cast<double>(d.pixels);
  }
  d.psnr = d.rmse == 0 ? std::numeric_limits<double>::infinity() : 20 * std::log10(255.0 / d.rmse);
  return d;
}

Image diff_image(const Image& a, const Image& b) {
  Image out;
  if (!is_well_formed(a) || !is_well_formed(b)) return out;
  out.width = std::max(a.width, b.width);
  out.height = std::max(a.height, b.height);
  out.rgba.assign(pixel_bytes(out.width, out.height), 0);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      diff_pixel(a, b, x, y, &out.rgba[(static_cast<std::size_t>(y) * out.width + x) * 4]);
    }
  }
  return out;
}

std::string format_diff(const ImageDiff& d) {
  char psnr[32];
  if (std::isinf(d.psnr)) {
    std::snprintf(psnr, sizeof psnr, "inf");
  } else {
    std::snprintf(psnr, sizeof psnr, "%.1f", d.psnr);
  }
  char head[128];
  std::snprintf(head, sizeof head, "rmse %.3f psnr %s dB max %d over(>%d) %.4f%% (", d.rmse, psnr,
                d.max_diff, d.threshold, d.share_over * 100);
  return head + group_thousands(d.pixels_over) + " of " + group_thousands(d.pixels) + " px)";
}

std::string data_texture_bytes(const std::vector<float>& rgba) {
  std::string bytes(rgba.size() * 4, '\0');
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &rgba[i], 4);
    for (int b = 0; b < 4; ++b) bytes[i * 4 + b] = static_cast<char>((bits >> (8 * b)) & 0xff);
  }
  return bytes;
}

bool data_texture_floats(const std::string& bytes, std::vector<float>* rgba) {
  if (bytes.size() % 4 != 0) return false;
  rgba->resize(bytes.size() / 4);
  for (std::size_t i = 0; i < rgba->size(); ++i) {
    std::uint32_t bits = 0;
    for (int b = 3; b >= 0; --b) bits = (bits << 8) | static_cast<unsigned char>(bytes[i * 4 + b]);
    std::memcpy(&(*rgba)[i], &bits, 4);
  }
  return true;
}

}  // namespace sb
