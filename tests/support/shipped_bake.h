// A shipped scene (variants/NAME.json) loaded and baked from the source tree's master: what the
// golden tests start from.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "pipeline/bake.h"
#include "scene/scene.h"

namespace sb_test {

struct ShippedBake {
  sb::Scene scene;
  sb::BakedShader baked;
};

// Empty, with the reason in diags, when the scene does not load or bake.
inline std::optional<ShippedBake> bake_shipped(const std::string& name, sb::Diagnostics& diags) {
  const std::filesystem::path source_dir = SB_SOURCE_DIR;
  auto scene = sb::load_scene(source_dir / "variants" / (name + ".json"), diags);
  if (!scene) return std::nullopt;
  auto baked = sb::bake_scene(*scene, sb::BakeOptions{source_dir / "shaders_src"}, diags);
  if (!baked) return std::nullopt;
  return ShippedBake{std::move(*scene), std::move(*baked)};
}

}  // namespace sb_test
