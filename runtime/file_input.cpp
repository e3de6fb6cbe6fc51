#include "runtime/file_input.h"

#include <fcntl.h>
#include <stb_image.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstring>
#include <string>

namespace sbrt {
namespace {

// Closes the descriptor on every return path.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

bool read_all(int fd, std::string* out) {
  std::size_t done = 0;
  while (done < out->size()) {
    ssize_t n = ::read(fd, out->data() + done, out->size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) break;  // the file shrank while read: what was there
    done += static_cast<std::size_t>(n);
  }
  out->resize(done);
  return true;
}

// The file is a PNG (every image this product reads or writes is one: stb would also take a
// TGA, which has no signature, and fuzz_png's 17 bytes decoded to 14.8 million pixels), and
// its chunks each fit in the bytes that follow them: stb trusts a chunk's stated length and
// allocates for it before reading (a 45-byte file whose IDAT claimed 2 GB allocated 2 GB). A
// PNG that ends without IEND is left to stb.
bool png_chunks_fit(const std::string& bytes, std::string* error) {
  static const char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (bytes.compare(0, 8, kSignature, 8) != 0) {
    *error = "not an image: not a PNG file (no PNG signature)";
    return false;
  }
  std::size_t at = 8;
  while (bytes.size() - at >= 8) {
    std::uint32_t length = 0;
    for (int i = 0; i < 4; ++i) length = length << 8 | static_cast<unsigned char>(bytes[at + i]);
    const std::string type = bytes.substr(at + 4, 4);
    const std::size_t left = bytes.size() - at - 8;
    if (length > left) {
      *error = "not an image: PNG chunk \"" + type + "\" at byte " + std::to_string(at) +
               " claims " + std::to_string(length) + " bytes, and " + std::to_string(left) +
               " follow (truncated or corrupt)";
      return false;
    }
    if (type == "IEND") return true;
    at += 8 + static_cast<std::size_t>(length) + std::min<std::size_t>(4, left - length);
  }
  return true;
}

}  // namespace

std::optional<std::string> read_input_file(const std::filesystem::path& path, std::string* error,
                                           std::uintmax_t max_bytes) {
  const std::string prefix = "cannot read " + path.string() + ": ";
  // O_NONBLOCK: opening a fifo must not wait for a writer; it is refused below.
  Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  struct stat st {};
  if (f.fd < 0 || ::fstat(f.fd, &st) != 0) {
    *error = prefix + std::strerror(errno);
    return std::nullopt;
  }
  if (!S_ISREG(st.st_mode)) {
    *error = prefix + (S_ISDIR(st.st_mode) ? "it is a directory" : "not a regular file");
    return std::nullopt;
  }
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    *error = prefix + std::to_string(st.st_size) + " bytes is over the input limit of " +
             std::to_string(max_bytes) + " bytes";
    return std::nullopt;
  }
  std::string out(static_cast<std::size_t>(st.st_size), '\0');
  if (!read_all(f.fd, &out)) {
    *error = prefix + std::strerror(errno);
    return std::nullopt;
  }
  return out;
}

bool check_image_header(const std::string& bytes, int* width, int* height, std::string* error) {
  int channels = 0;
  if (!png_chunks_fit(bytes, error)) return false;
  if (bytes.size() > static_cast<std::size_t>(INT_MAX) ||
      !stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                             static_cast<int>(bytes.size()), width, height, &channels)) {
    const char* reason = stbi_failure_reason();
    *error = std::string("not an image: ") + (reason != nullptr ? reason : "unknown format");
    return false;
  }
  const auto pixels = static_cast<std::uint64_t>(*width) * static_cast<std::uint64_t>(*height);
  if (*width > kMaxImageSide || *height > kMaxImageSide || pixels > kMaxImagePixels) {
    *error = "image is " + std::to_string(*width) + "x" + std::to_string(*height) +
             ", over the limit of " + std::to_string(kMaxImagePixels) + " pixels (" +
             std::to_string(kMaxImageSide) + " per side)";
    return false;
  }
  return true;
}

}  // namespace sbrt
