// Every limit the tool puts on its input, in one place; docs/scene-format.md ("Limits") lists
// them for users. Each is far above what a real scene needs and low enough that a hostile or
// broken input is refused quickly, naming the limit, instead of exhausting time or memory.
#pragma once

#include <cstddef>
#include <cstdint>

#include "runtime/limits.h"

namespace sb {

// Shared with the runtime: input file size, JSON nesting and values, variants per manifest,
// diagnostics printed.
using sbrt::kMaxErrorsReported;
using sbrt::kMaxInputBytes;
using sbrt::kMaxJsonDepth;
using sbrt::kMaxJsonPointerBytes;
using sbrt::kMaxJsonValues;
using sbrt::kMaxVariants;
// Objects in a scene: past 1024 their tables go into a data texture, whose 1024x2048 texels
// hold about 400k triangles with their hierarchy; 131072 (2^17) keeps a bake within seconds.
inline constexpr std::size_t kMaxObjects = std::size_t{1} << 17;
// Bounded objects a scene may keep in the shader's code ("geometry": "code"): each is constants
// the compilers fold one by one, so past a few thousand a compile takes minutes and gigabytes
// (16,384 spheres: 44.5 s; 4096: 2 s of CPU, 78 MB; bench/results/limits.md). A scene over it is
// refused at its "geometry" field; "auto" (the default) moves the tables to the data texture long
// before.
inline constexpr std::size_t kMaxCodeObjects = 4096;
// The data texture that holds a large scene's tables (geometry "texture"): its width, and its
// most rows, 2048, the smallest GL_MAX_TEXTURE_SIZE that OpenGL ES 3.00 promises. Two million
// texels: about 400k triangles with their hierarchy.
inline constexpr int kDataTextureWidth = 1024;
inline constexpr int kMaxDataTextureRows = 2048;
// Lights, materials, named views and textures in a scene.
inline constexpr std::size_t kMaxLights = 16;
inline constexpr std::size_t kMaxMaterials = 256;
inline constexpr std::size_t kMaxViews = 64;
inline constexpr std::size_t kMaxTextures = 16;
// The largest side of a generated texture, in pixels.
inline constexpr int kMaxTextureSide = 8192;
// RGBA bytes of all a scene's textures together (eight 2048x2048 textures).
inline constexpr std::uint64_t kMaxTextureBytes = 128ull << 20;
// Bytes of a scene's name.
inline constexpr std::size_t kMaxNameBytes = 64;
// Parentheses inside one another in a preprocessor #if expression.
inline constexpr int kMaxExpressionDepth = 64;
// #include inside one another.
inline constexpr int kMaxIncludeDepth = 32;

}  // namespace sb
