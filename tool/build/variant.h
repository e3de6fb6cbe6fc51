// One variant to build: a scene on a target with its options. The build, the manifest and the
// cache all take it.
#pragma once

#include <string>

#include "pipeline/target.h"

namespace sb {

struct VariantRequest {
  std::string scene_file;
  Target target = Target::Glsl330;
  OptLevel opt = kDefaultOptLevel;
  bool force_mediump = false;  // ES targets: mediump fragment precision even where highp exists
  bool minify = false;         // the minified form (glsl/minify.h)
};

// A variant's name, "lite-glsl330": the scene's name (its file's stem) and the target's. Files,
// manifest entries, the CLI's and the report's variant selectors all use it.
inline std::string variant_name(const std::string& scene, Target target) {
  return scene + "-" + target_info(target).name;
}

}  // namespace sb
