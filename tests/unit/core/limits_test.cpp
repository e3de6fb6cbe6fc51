// The limits headers (tool/core/limits.h, runtime/limits.h) are the one place each limit is
// set; the copies outside C++ (the JSON Schemas, the WebGL viewer, docs/scene-format.md's
// table) are checked against them here, so changing a limit without them fails.
#include "core/limits.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "core/fsutil.h"
#include "runtime/limits.h"

namespace {

using namespace sb;
namespace fs = std::filesystem;

std::string read_source(const char* path) {
  std::string error;
  auto text = read_file(fs::path(SB_SOURCE_DIR) / path, &error);
  EXPECT_TRUE(text) << error;
  return text.value_or("");
}

nlohmann::json read_json(const char* path) {
  return nlohmann::json::parse(read_source(path));
}

// The row of docs/scene-format.md's limits table that starts with `what`: its limit cell.
std::string doc_limit(const std::string& what) {
  const std::string text = read_source("docs/scene-format.md");
  std::smatch m;
  const std::regex row("\\| " + what + " +\\| ([^|]*?) *\\|");
  EXPECT_TRUE(std::regex_search(text, m, row)) << "docs/scene-format.md has no row " << what;
  return m.size() > 1 ? m[1].str() : "";
}

TEST(Limits, ManifestSchemaTextureSidesAreTheImageLimit) {
  const std::string dump = read_json("schema/manifest.schema.json").dump();
  // The "maximum" of a texture's width and height (nlohmann dumps keys in order).
  const std::regex side(
      R"re("(width|height)":\{(?:"description":"[^"]*",)?"maximum":(\d+),"minimum":1)re");
  int found = 0;
  for (auto it = std::sregex_iterator(dump.begin(), dump.end(), side); it != std::sregex_iterator();
       ++it, ++found) {
    EXPECT_EQ(std::stoi((*it)[2].str()), sbrt::kMaxImageSide) << (*it)[0].str();
  }
  // A texture's and a reference image's (issue 33) width and height.
  EXPECT_EQ(found, 4) << "schema/manifest.schema.json: the textures' and references' sides";
}

TEST(Limits, SceneSchemaTextureSizesStopAtTheTextureLimit) {
  const std::string dump = read_json("schema/scene.schema.json").dump();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dump, m, std::regex(R"("enum":\[1,2,4,([0-9,]*)\])")));
  const std::string sizes = m[1].str();
  EXPECT_EQ(sizes.substr(sizes.rfind(',') + 1), std::to_string(kMaxTextureSide));
  EXPECT_NE(dump.find("A power of two up to " + std::to_string(kMaxTextureSide) + "."),
            std::string::npos);
}

TEST(Limits, WebViewerSizeIsTheRenderLimit) {
  const std::string js = read_source("runtime/web/viewer.js");
  const std::string n = std::to_string(sbrt::kMaxRenderSide);
  EXPECT_NE(js.find("w <= " + n + " && h <= " + n), std::string::npos)
      << "runtime/web/viewer.js parses --size-like sizes up to kMaxRenderSide";
}

TEST(Limits, SceneFormatTableSaysWhatTheHeadersSay) {
  EXPECT_EQ(doc_limit("texture size"), std::to_string(kMaxTextureSide) + " per side");
  EXPECT_EQ(doc_limit("an image decoded \\(`compare`, a manifest's texture\\), from its header "
                      "before decoding"),
            "8192 × 8192 pixels, " + std::to_string(sbrt::kMaxImageSide) + " per side");
  EXPECT_EQ(sbrt::kMaxImagePixels, 8192ull * 8192);
  EXPECT_EQ(doc_limit("textures in a scene"), std::to_string(kMaxTextures));
  EXPECT_EQ(doc_limit("variants in a variants file, a build or a manifest"),
            std::to_string(sbrt::kMaxVariants));
  EXPECT_EQ(doc_limit("`#include` nested"), std::to_string(kMaxIncludeDepth) + " deep");
  EXPECT_EQ(doc_limit("diagnostics printed by one command \\(the rest are counted\\)"),
            std::to_string(sbrt::kMaxErrorsReported));
  EXPECT_EQ(doc_limit("lights / materials / named views"), std::to_string(kMaxLights) + " / " +
                                                               std::to_string(kMaxMaterials) +
                                                               " / " + std::to_string(kMaxViews));
}

}  // namespace
