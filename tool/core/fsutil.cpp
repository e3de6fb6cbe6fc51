#include "core/fsutil.h"

#include <sys/stat.h>

#include <map>
#include <tuple>

#include "runtime/file_input.h"
#include "runtime/file_output.h"

namespace sb {
namespace fs = std::filesystem;
namespace {

fs::path folder_of(const fs::path& path) {
  return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

// A file's identity: its device and inode (symlinks followed), or, for a path not there yet,
// its nearest existing folder's and the rest of the path, lexically normal.
using FileKey = std::tuple<dev_t, ino_t, std::string>;

std::optional<FileKey> file_key(const fs::path& path) {
  std::error_code ec;
  fs::path p = path.is_absolute() ? path : fs::current_path(ec) / path;
  if (ec) return std::nullopt;
  fs::path rest;
  struct stat st {};
  while (::stat(p.c_str(), &st) != 0) {
    if (p == p.parent_path()) return std::nullopt;
    rest = p.filename() / rest;
    p = p.parent_path();
  }
  return FileKey{st.st_dev, st.st_ino, rest.lexically_normal().string()};
}

}  // namespace

bool check_outputs_apart(const std::vector<fs::path>& inputs, const std::vector<fs::path>& outputs,
                         std::string* error) {
  std::map<FileKey, const fs::path*> read;
  for (const auto& in : inputs) {
    if (auto key = file_key(in)) read.emplace(*key, &in);
  }
  std::map<FileKey, const fs::path*> written;
  for (const auto& out : outputs) {
    auto key = file_key(out);
    if (!key) continue;  // no folder of it exists (a relative path with no working directory)
    if (auto it = read.find(*key); it != read.end()) {
      *error = "output " + out.string() + " is also input " + it->second->string();
      return false;
    }
    auto [it, added] = written.emplace(*key, &out);
    if (!added) {
      *error = "outputs " + it->second->string() + " and " + out.string() + " are the same file";
      return false;
    }
  }
  return true;
}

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
