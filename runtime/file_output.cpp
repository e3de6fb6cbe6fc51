#include "runtime/file_output.h"

#include <fcntl.h>
#include <png.h>
#include <signal.h>
#include <sys/random.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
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

// This machine's name, cut to what is safe and short in a file name.
std::string host_part() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) return "host";
  std::string out;
  for (const char* c = host; *c != '\0' && out.size() < 32; ++c) {
    const bool safe = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') ||
                      (*c >= '0' && *c <= '9') || *c == '-';
    out += safe ? *c : '_';
  }
  return out.empty() ? "host" : out;
}

// 64 bits from the kernel's random source; a clock and a counter only if that fails.
std::string random_part() {
  std::uint64_t bits = 0;
  if (::getrandom(&bits, sizeof bits, 0) != static_cast<ssize_t>(sizeof bits)) {
    static std::atomic<std::uint64_t> counter{0};
    bits = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
           (counter++ << 48);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(bits));
  return hex;
}

}  // namespace

// The host, the pid and 64 random bits keep concurrent writers apart: other threads, other
// processes, and other machines sharing the folder (a cache on a network file system), where
// pids repeat. The target's name is cut to 64 bytes so that the temporary name stays under
// NAME_MAX; the leading dot hides it from globs like *.png.
fs::path temporary_path_for(const fs::path& path) {
  return path.parent_path() /
         (temporary_prefix_for(path) + std::to_string(::getpid()) + "." + random_part());
}

std::string temporary_prefix_for(const fs::path& path) {
  return "." + path.filename().string().substr(0, 64) + kTemporaryInfix + host_part() + ".";
}

namespace {

// The pid in a temporary's name after `prefix` ("123.0123456789abcdef" -> 123), 0 if none.
pid_t temporary_pid(const std::string& name, const std::string& prefix) {
  if (name.compare(0, prefix.size(), prefix) != 0) return 0;
  const std::string rest = name.substr(prefix.size());
  const auto dot = rest.find('.');
  if (dot == 0 || dot == std::string::npos || rest.size() - dot - 1 != 16) return 0;
  pid_t pid = 0;
  for (std::size_t i = 0; i < dot; ++i) {
    if (rest[i] < '0' || rest[i] > '9' || pid > 100000000) return 0;
    pid = pid * 10 + (rest[i] - '0');
  }
  return pid;
}

}  // namespace

int reclaim_stale_temporaries(const fs::path& path) {
  const std::string prefix = temporary_prefix_for(path);
  std::error_code ec;
  int removed = 0;
  fs::directory_iterator it(folder_of(path), ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const pid_t pid = temporary_pid(name, prefix);
    // Only this host's writers, and only those that are gone: a live one is mid-write.
    if (pid <= 0 || pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::error_code kind_ec;
    if (!it->is_regular_file(kind_ec) || ::unlink(it->path().c_str()) != 0) continue;
    ++removed;
  }
  return removed;
}

namespace {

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

}  // namespace

bool check_output_kind(const fs::path& path, std::string* error) {
  std::error_code ec;
  auto st = fs::status(path, ec);
  // Not there is fine; a symlink loop or a name too long is not, and is never replaced.
  if (ec && st.type() != fs::file_type::not_found) {
    set_error(error, "cannot write " + path.string() + ": " + ec.message());
    return false;
  }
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
  fs::path tmp = temporary_path_for(path);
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
  reclaim_stale_temporaries(path);
  return true;
}

namespace {

void append_png_bytes(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), size);
}

// libpng reports errors by longjmp: nothing here has a destructor to skip but `out`, which
// lives in the caller. zlib level 3 with adaptive filters: the fastest level that still writes
// smaller files than stb_image_write did (bench/results/png_encoding.md).
bool encode_png_into(int width, int height, const std::uint8_t* rgba, std::string* out) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, append_png_bytes, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    png_write_row(png, const_cast<png_bytep>(rgba + row * static_cast<std::size_t>(y)));
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::optional<std::string> encode_png(int width, int height, const std::uint8_t* rgba) {
  std::string png;
  if (rgba == nullptr || width < 1 || height < 1 || !encode_png_into(width, height, rgba, &png) ||
      png.empty()) {
    return std::nullopt;
  }
  return png;
}

bool write_png_atomic(const fs::path& path, int width, int height, const std::uint8_t* rgba,
                      std::string* error) {
  // Encoding into memory first means a failed encode never touches the file system.
  const auto png = encode_png(width, height, rgba);
  if (!png) {
    set_error(error, "PNG encoding failed");
    return false;
  }
  return write_file_atomic(path, *png, error);
}

}  // namespace sbrt
