// The one output writer of the runtime and the tool (tool/core/fsutil re-exports it): a file is
// written whole or not at all, to a temporary file beside the target, then renamed over it, so
// that a reader never sees half a file and an error leaves none behind; an existing target that
// is not a regular file (a directory, a device, a fifo) is refused, never replaced. The viewer's
// screenshots and every output of the tool go through here.
#ifndef SHADERBAKE_RUNTIME_FILE_OUTPUT_H_
#define SHADERBAKE_RUNTIME_FILE_OUTPUT_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace sbrt {

// Whether `path` may be replaced: absent or a regular file.
bool check_output_kind(const std::filesystem::path& path, std::string* error);
// Whether `path` may be written now: check_output_kind, in a folder that exists.
bool check_output_file(const std::filesystem::path& path, std::string* error);

// On failure returns false and sets *error (when error is not null), naming `path`.
bool write_file_atomic(const std::filesystem::path& path, std::string_view bytes,
                       std::string* error);

// The temporary file write_file_atomic writes before its rename: beside `path`, named after it,
// this host, this process and random bits, so that writers on machines sharing a folder never
// pick the same name. Each call gives a new name.
// Its name is temporary_prefix_for(path) + "PID.RANDOM", the prefix "." + the name (cut to 64
// bytes) + kTemporaryInfix + "HOST.": a dot file, which install() leaves out
// (cmake/ShaderbakeFunctions.cmake excludes the pattern ".*.tmp.*").
std::filesystem::path temporary_path_for(const std::filesystem::path& path);
inline constexpr const char* kTemporaryInfix = ".tmp.";
std::string temporary_prefix_for(const std::filesystem::path& path);

// A killed writer leaves its temporary behind. After each write, the temporaries of `path` left
// by this host's processes that no longer run are removed (a live one may be mid-write, and a
// pid is only meaningful on its own host); returns how many.
int reclaim_stale_temporaries(const std::filesystem::path& path);

// 8-bit RGBA, tightly packed, top row first, as PNG bytes; nullopt when encoding fails.
std::optional<std::string> encode_png(int width, int height, const std::uint8_t* rgba);

// 8-bit RGBA, tightly packed, top row first, as a PNG written atomically. The caller checks the
// size (rgba holds width * height * 4 bytes).
bool write_png_atomic(const std::filesystem::path& path, int width, int height,
                      const std::uint8_t* rgba, std::string* error);

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_FILE_OUTPUT_H_
