// Reading and writing the tool's files. Output files are written whole or not at all: the
// runtime's write_file_atomic (the lowest layer the tool and the runtime share) does it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "runtime/file_output.h"

namespace sb {

using sbrt::write_file_atomic;
std::optional<std::string> read_file(const std::filesystem::path& path, std::string* error);

}  // namespace sb
