#include "core/fsutil.h"

#include "runtime/file_input.h"
#include "runtime/file_output.h"

namespace sb {
namespace fs = std::filesystem;
namespace {

fs::path folder_of(const fs::path& path) {
  return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

}  // namespace

bool check_output_file(const fs::path& path, std::string* error, bool folder_created) {
  if (!folder_created) return sbrt::check_output_file(path, error);
  return sbrt::check_output_kind(path, error) && check_output_dir(folder_of(path), error);
}

bool check_output_dir(const fs::path& dir, std::string* error) {
  std::error_code ec;
  fs::path p = dir.empty() ? fs::path(".") : dir;
  while (!fs::exists(fs::status(p, ec))) {
    if (!p.has_parent_path() || p.parent_path() == p) return true;  // a relative path's root: "."
    p = p.parent_path();
  }
  if (!fs::is_directory(p, ec)) {
    *error = "cannot create directory " + dir.string() + ": " + p.string() +
             " exists and is not a directory";
    return false;
  }
  return true;
}

bool make_output_dir(const fs::path& dir, std::string* error) {
  if (!check_output_dir(dir, error)) return false;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create directory " + dir.string() + ": " + ec.message();
    return false;
  }
  return true;
}

std::optional<std::string> read_file(const fs::path& path, std::string* error,
                                     std::uintmax_t max_bytes) {
  return sbrt::read_input_file(path, error, max_bytes);
}

}  // namespace sb
