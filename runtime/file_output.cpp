#include "runtime/file_output.h"

#include <stb_image_write.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>
#include <vector>

namespace sbrt {
namespace {

void set_error(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
}

// The pid and a per-process counter keep concurrent writers (other processes, other threads)
// from sharing a temporary file; the leading dot hides it from globs like *.png.
std::filesystem::path temp_path_for(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + path.filename().string() + ".tmp." +
                           std::to_string(static_cast<long>(::getpid())) + "." +
                           std::to_string(counter.fetch_add(1));
  return path.parent_path() / name;
}

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

bool write_file_atomic(const std::filesystem::path& path, std::string_view bytes,
                       std::string* error) {
  const std::filesystem::path temp = temp_path_for(path);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) {
      set_error(error, "cannot write " + path.string() + ": " + std::strerror(errno));
      return false;
    }
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      set_error(error, "cannot write " + path.string());
      std::remove(temp.c_str());
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    set_error(error, "cannot write " + path.string() + ": " + ec.message());
    std::remove(temp.c_str());
    return false;
  }
  return true;
}

bool write_png_atomic(const std::filesystem::path& path, int width, int height,
                      const std::uint8_t* rgba, std::string* error) {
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
