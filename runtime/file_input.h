// The one input reader of the runtime and the tool (tool/core/fsutil wraps it): regular files
// only, up to a size cap, so that a device or fifo named as input (/dev/zero) is an error
// rather than a read until memory runs out, and a fifo does not block the reader.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "runtime/limits.h"

namespace sbrt {

// The file's bytes, or std::nullopt with *error naming the file and the reason.
std::optional<std::string> read_input_file(const std::filesystem::path& path, std::string* error,
                                           std::uintmax_t max_bytes = kMaxInputBytes);

// The size an image file's header states (PNG, or any format stb_image reads), read without
// decoding; false with *error when it is not an image or is over kMaxImageSide per side or
// kMaxImagePixels. Every image the runtime and the tool decode is checked here first.
bool check_image_header(const std::string& bytes, int* width, int* height, std::string* error);

}  // namespace sbrt
