// Output files are written whole or not at all: to a temporary file beside the target, then
// renamed over it, so an error never leaves a half-written output behind.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace sb {

bool write_file_atomic(const std::filesystem::path& path, const std::string& content,
                       std::string* error);
std::optional<std::string> read_file(const std::filesystem::path& path, std::string* error);

}  // namespace sb
