#include "runtime/file_output.h"

#include <fcntl.h>
#include <stb_image_write.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>
#include <vector>

namespace sbrt {
namespace fs = std::filesystem;
namespace {

void set_error(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
}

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

bool write_all(int fd, std::string_view content) {
  std::size_t done = 0;
  while (done < content.size()) {
    ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

bool check_output_kind(const fs::path& path, std::string* error) {
  std::error_code ec;
  auto st = fs::status(path, ec);
  if (fs::is_directory(st)) {
    set_error(error, "cannot write " + path.string() + ": it is a directory");
    return false;
  }
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    set_error(error, "cannot write " + path.string() +
                         ": it exists and is not a regular file (a device, fifo or socket is never "
                         "replaced)");
    return false;
  }
  return true;
}

bool check_output_file(const fs::path& path, std::string* error) {
  if (!check_output_kind(path, error)) return false;
  std::error_code ec;
  if (!fs::is_directory(folder_of(path), ec)) {
    set_error(error, "cannot write " + path.string() + ": folder " + folder_of(path).string() +
                         " does not exist");
    return false;
  }
  return true;
}

bool write_file_atomic(const fs::path& path, std::string_view bytes, std::string* error) {
  if (!check_output_file(path, error)) return false;
  fs::path tmp = temp_path_for(path);
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    set_error(error, reason("write", path, errno));
    return false;
  }
  bool written = write_all(fd, bytes);
  int err = errno;
  if (::close(fd) != 0 && written) {
    written = false;
    err = errno;
  }
  if (!written || ::rename(tmp.c_str(), path.c_str()) != 0) {
    if (written) err = errno;
    ::unlink(tmp.c_str());
    set_error(error, reason("write", path, err));
    return false;
  }
  return true;
}

bool write_png_atomic(const fs::path& path, int width, int height, const std::uint8_t* rgba,
                      std::string* error) {
  // Encoding into memory first means a failed encode never touches the file system.
  std::vector<std::uint8_t> png;
  if (rgba == nullptr ||
      stbi_write_png_to_func(append_bytes, &png, width, height, 4, rgba, width * 4) == 0 ||
      png.empty()) {
    set_error(error, "PNG encoding failed");
    return false;
  }
  return write_file_atomic(
      path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), error);
}

}  // namespace sbrt
