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

}  // namespace sbrt
