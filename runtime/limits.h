// The limits the runtime shares with the tool (tool/core/limits.h holds the tool's own);
// docs/scene-format.md ("Limits") lists them all for users.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sbrt {

// The largest file read as input (a scene, a shader, a manifest, a PNG).
inline constexpr std::uintmax_t kMaxInputBytes = 64u << 20;
// Arrays and objects inside one another in a JSON document (a scene nests 5 deep, a manifest 6).
inline constexpr int kMaxJsonDepth = 64;
// Values (numbers, strings, arrays, ...) in one JSON document: 100k triangles are about 1.65M
// (a scene at the limit parses in about 2 s, about 400 MB). Without it a 64 MiB file of zeros
// took about 10 GB to parse with positions.
inline constexpr std::size_t kMaxJsonValues = std::size_t{1} << 21;
// Bytes of a value's JSON pointer ("/materials/NAME/albedo/0"), that is of the member names on
// its path: each value's position is kept under its pointer.
inline constexpr std::size_t kMaxJsonPointerBytes = 256;
// Variants (and textures) in one build, one variants file or one manifest.
inline constexpr std::size_t kMaxVariants = 1024;
// An image decoded (a manifest's texture, an image `compare` reads): at most this many pixels
// (and kMaxImageSide per side, below), checked against the file's header before anything is
// decoded, since a decoder allocates what the header says. 8192x8192 is the largest texture a
// scene makes and the largest `--size` frame (256 MiB of RGBA); a 16384^2 PNG of 255 KB would
// take 1 GiB.
inline constexpr std::uint64_t kMaxImagePixels = 8192ull * 8192;
// Errors reported for one input; the rest are counted in one line.
inline constexpr std::size_t kMaxErrorsReported = 100;
// The largest side of an image read or written, a surface or a manifest texture: stb would
// otherwise trust a header's 2^31 x 2^31.
inline constexpr int kMaxImageSide = 16384;
// The largest side of a frame the tool's and the viewers' --size asks for.
inline constexpr int kMaxRenderSide = 8192;

// The ray depths a variant can trace: a scene's max_depth and cfg_depth lie in this range,
// and a variant whose depth is live sizes its trace stack for the scene's "max" (kMaxDepth
// when it gives none; the manifest's max_depth).
inline constexpr int kMinDepth = 1;
inline constexpr int kMaxDepth = 8;
constexpr bool depth_in_range(double depth) {
  return depth >= kMinDepth && depth <= kMaxDepth;
}

}  // namespace sbrt
