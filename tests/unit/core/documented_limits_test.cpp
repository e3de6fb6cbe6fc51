// The limits docs/scene-format.md ("Limits") promises, each at its documented number: the
// numbers are written here, as the docs state them, not read from core/limits.h, so a limit
// changed in the code and not in the docs (or the other way) fails. At the limit the input is
// accepted; one past it, refused with an error naming the limit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/diagnostics.h"
#include "core/fsutil.h"
#include "core/image.h"
#include "pipeline/bake.h"
#include "pipeline/preprocess.h"
#include "scene/scene.h"
#include "support/temp_dir.h"
#include "support/test_scenes.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: " << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// kMinimalScene with its one light or material (the text `one`) replaced by n entries, each
// made by entry(i); the parsed scene (std::nullopt on errors), the errors in *errors.
template <typename Entry>
std::optional<Scene> with_n(const std::string& one, int n, const Entry& entry,
                            std::string* errors) {
  std::string many;
  for (int i = 0; i < n; ++i) many += std::string(i ? ", " : "") + entry(i);
  Diagnostics diags;
  auto scene = parse_scene(replaced(sb_test::kMinimalScene, one, many), "limits.json", diags);
  *errors = format_diagnostics(diags);
  return scene;
}

template <typename Entry>
void expect_limit(const std::string& one, int limit, const std::string& what, const Entry& entry) {
  std::string errors;
  EXPECT_TRUE(with_n(one, limit, entry, &errors)) << what << " at the limit: " << errors;
  EXPECT_FALSE(with_n(one, limit + 1, entry, &errors)) << what << " past the limit";
  EXPECT_NE(errors.find(std::to_string(limit + 1) + " " + what + " is over the limit of " +
                        std::to_string(limit)),
            std::string::npos)
      << errors;
}

TEST(DocumentedLimits, LightsAndMaterials) {
  expect_limit(R"({"position": [0, 5, 0]})", 16, "lights",
               [](int i) { return R"({"position": [)" + std::to_string(i) + ", 5, 0]}"; });
  expect_limit(R"("m": {"type": "diffuse"})", 256, "materials", [](int i) {
    return i == 0 ? std::string(R"("m": {"type": "diffuse"})")
                  : "\"m" + std::to_string(i) + R"(": {"type": "diffuse"})";
  });
}

// Views and textures are objects of their own: n entries, inserted after the name.
std::string named_entries(const std::string& key, int n, const std::string& body) {
  std::string out = "\"" + key + "\": {";
  for (int i = 0; i < n; ++i)
    out += std::string(i ? ", " : "") + "\"x" + std::to_string(i) + "\": " + body;
  return out + "},";
}

void expect_named_limit(const std::string& key, int limit, const std::string& body) {
  for (int n : {limit, limit + 1}) {
    Diagnostics diags;
    auto scene = parse_scene(replaced(sb_test::kMinimalScene, "\"name\": \"t\",",
                                      "\"name\": \"t\", " + named_entries(key, n, body)),
                             "limits.json", diags);
    const std::string errors = format_diagnostics(diags);
    if (n == limit) {
      EXPECT_TRUE(scene) << key << " at the limit: " << errors;
      continue;
    }
    EXPECT_FALSE(scene) << key << " past the limit";
    EXPECT_NE(errors.find(std::to_string(limit + 1) + " " + key + " is over the limit of " +
                          std::to_string(limit)),
              std::string::npos)
        << errors;
  }
}

TEST(DocumentedLimits, NamedViewsAndTextures) {
  expect_named_limit("views", 64, R"({"position": [0, 0, 5], "target": [0, 0, 0]})");
  expect_named_limit("textures", 16, R"({"generator": "checker", "width": 2, "height": 2})");
}

// A texture is at most 8192 pixels a side (and a power of two): 8192 is accepted, 16384 not.
TEST(DocumentedLimits, TextureSide) {
  for (int side : {8192, 16384}) {
    Diagnostics diags;
    auto scene = parse_scene(
        replaced(sb_test::kMinimalScene, "\"name\": \"t\",",
                 R"("name": "t", "textures": {"big": {"generator": "checker", "width": )" +
                     std::to_string(side) + R"(, "height": 1}},)"),
        "limits.json", diags);
    const std::string errors = format_diagnostics(diags);
    if (side == 8192) {
      EXPECT_TRUE(scene) << errors;
    } else {
      EXPECT_FALSE(scene);
      EXPECT_NE(errors.find("up to 8192"), std::string::npos) << errors;
    }
  }
}

// A PNG read is at most 16384 pixels a side: a 16384x1 image reads, a 16385x1 one is refused
// from its header.
TEST(DocumentedLimits, PngSide) {
  const test::ScopedTempDir dir("sb_limits_png");
  for (int side : {16384, 16385}) {
    Image image;
    image.width = side;
    image.height = 1;
    image.rgba.assign(static_cast<std::size_t>(side) * 4, 200);
    std::string error;
    const fs::path file = dir / ("w" + std::to_string(side) + ".png");
    ASSERT_TRUE(write_png_atomic(file, image, &error)) << error;
    auto read = read_png(file, &error);
    if (side == 16384) {
      ASSERT_TRUE(read) << error;
      EXPECT_EQ(read->width, 16384);
    } else {
      EXPECT_FALSE(read);
      // docs/scene-format.md: 8192 x 8192 pixels (67108864), 16384 per side.
      EXPECT_NE(error.find("16385x1, over the limit of 67108864 pixels (16384 per side)"),
                std::string::npos)
          << error;
    }
  }
}

// `#include` nested 32 deep: 32 files open at once (the main file and a chain of 31 includes)
// preprocess, 33 are refused.
TEST(DocumentedLimits, IncludeDepth) {
  for (int files : {32, 33}) {
    const test::ScopedTempDir dir("sb_limits_include");
    auto name = [](int i) {
      return i == 0 ? std::string("main.frag") : "f" + std::to_string(i) + ".glsl";
    };
    for (int i = 0; i < files; ++i) {
      std::ofstream out(dir / name(i));
      if (i + 1 < files) out << "#include \"" << name(i + 1) << "\"\n";
      out << "float v" << i << ";\n";
    }
    Diagnostics diags;
    auto text = preprocess(dir / "main.frag", {}, nullptr, diags);
    if (files == 32) {
      EXPECT_TRUE(text) << format_diagnostics(diags);
    } else {
      EXPECT_FALSE(text);
      EXPECT_NE(format_diagnostics(diags).find("limit of 32"), std::string::npos)
          << format_diagnostics(diags);
    }
  }
}

// Every input is at most 64 MiB: a file of exactly 64 MiB reads, one byte more is refused
// (sparse files: nothing is written to disk).
TEST(DocumentedLimits, InputSize) {
  const test::ScopedTempDir dir("sb_limits_input");
  constexpr std::uintmax_t kMiB = 1024 * 1024;
  for (std::uintmax_t size : {64 * kMiB, 64 * kMiB + 1}) {
    const fs::path file = dir / ("in" + std::to_string(size));
    { std::ofstream(file) << ""; }
    fs::resize_file(file, size);
    std::string error;
    auto text = read_file(file, &error);
    if (size == 64 * kMiB) {
      ASSERT_TRUE(text) << error;
      EXPECT_EQ(text->size(), size);
    } else {
      EXPECT_FALSE(text);
      EXPECT_NE(error.find("over the input limit of 67108864 bytes"), std::string::npos) << error;
    }
  }
}

// A scene's data texture is at most 1024 x 2048 texels. Boxes in a BVH are the cheapest way to
// fill it from JSON: each takes 108 texels (its 12 triangles and their nodes), so 19000 boxes
// (2052002 texels) bake into 2048 rows, and 19500 (2106002) are refused at `geometry`, the
// field that put the tables in a texture (rows are a power of two: 19500 boxes would take 4096).
std::optional<BakedShader> bake_boxes(int n, std::string* errors) {
  std::string objects;
  for (int i = 0; i < n; ++i) {
    objects += std::string(i ? ", " : "") + R"({"type": "box", "centre": [)" +
               std::to_string(2 * (i % 200)) + ", " + std::to_string(2 * (i / 200)) +
               R"(, 0], "size": [1, 1, 1], "material": "m"})";
  }
  const std::string text =
      replaced(replaced(sb_test::kMinimalScene, "\"name\": \"t\",",
                        R"("name": "t", "geometry": "texture", "acceleration": "bvh",)"),
               R"({"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"})", objects);
  Diagnostics diags;
  auto scene = parse_scene(text, "limits.json", diags);
  std::optional<BakedShader> baked;
  if (scene)
    baked = bake_scene(*scene, BakeOptions{fs::path(SB_SOURCE_DIR) / "shaders_src"}, diags);
  *errors = format_diagnostics(diags);
  return baked;
}

TEST(DocumentedLimits, DataTextureTexels) {
  std::string errors;
  auto baked = bake_boxes(19000, &errors);
  ASSERT_TRUE(baked) << errors;
  EXPECT_EQ(baked->data.width, 1024);
  EXPECT_EQ(baked->data.height, 2048);
  EXPECT_FALSE(bake_boxes(19500, &errors));
  EXPECT_NE(errors.find("limits.json:2:"), std::string::npos) << errors;
  EXPECT_NE(errors.find("error: the scene's tables need 2106002 texels, more than the data "
                        "texture's 1024x2048"),
            std::string::npos)
      << errors;
}

}  // namespace
}  // namespace sb
