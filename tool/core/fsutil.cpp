#include "core/fsutil.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "runtime/file_input.h"

namespace sb {
namespace fs = std::filesystem;
namespace {

std::string reason(const std::string& what, const fs::path& path, int err) {
  return "cannot " + what + " " + path.string() + ": " + std::strerror(err);
}

fs::path folder_of(const fs::path& path) {
  return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

// The pid and a per-process counter keep concurrent writers (other processes, other threads)
// from sharing a temporary file; the leading dot hides it from globs like *.png.
fs::path temp_path_for(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  std::string name = "." + path.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                     std::to_string(counter++);
  return path.parent_path() / name;
}

bool write_all(int fd, const std::string& content) {
  std::size_t done = 0;
  while (done < content.size()) {
    ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

bool check_output_file(const fs::path& path, std::string* error, bool folder_created) {
  std::error_code ec;
  auto st = fs::status(path, ec);
  if (fs::is_directory(st)) {
    *error = "cannot write " + path.string() + ": it is a directory";
    return false;
  }
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    *error = "cannot write " + path.string() +
             ": it exists and is not a regular file (a device, fifo or socket is never replaced)";
    return false;
  }
  if (folder_created) return check_output_dir(folder_of(path), error);
  if (!fs::is_directory(folder_of(path), ec)) {
    *error = "cannot write " + path.string() + ": folder " + folder_of(path).string() +
             " does not exist";
    return false;
  }
  return true;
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

bool write_file_atomic(const fs::path& path, const std::string& content, std::string* error) {
  if (!check_output_file(path, error)) return false;
  fs::path tmp = temp_path_for(path);
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    *error = reason("write", path, errno);
    return false;
  }
  bool written = write_all(fd, content);
  int err = errno;
  if (::close(fd) != 0 && written) {
    written = false;
    err = errno;
  }
  if (!written || ::rename(tmp.c_str(), path.c_str()) != 0) {
    if (written) err = errno;
    ::unlink(tmp.c_str());
    *error = reason("write", path, err);
    return false;
  }
  return true;
}

std::optional<std::string> read_file(const fs::path& path, std::string* error,
                                     std::uintmax_t max_bytes) {
  return sbrt::read_input_file(path, error, max_bytes);
}

}  // namespace sb
