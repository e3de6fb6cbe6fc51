// Building variants: runs the pipeline for every (scene, target) in parallel, then writes the
// outputs, the textures and manifest.json atomically and in a fixed order (byte-identical
// whatever -j).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "pipeline/pipeline.h"
#include "pipeline/target.h"

namespace sb {

struct VariantRequest {
  std::string scene_file;
  Target target = Target::Glsl330;
  OptLevel opt = kDefaultOptLevel;
  bool force_mediump = false;  // ES targets: mediump fragment precision even where highp exists
  bool minify = false;         // the minified form (pipeline/minify.h)
};

struct BuildOptions {
  std::filesystem::path output_dir;
  std::filesystem::path shader_dir;  // empty: the default master shader directory
  std::filesystem::path dump_dir;    // empty: no intermediates
  std::filesystem::path depfile;     // empty: none
  std::filesystem::path cache_dir;   // empty: no cache (pipeline/cache.h); unused with dump_dir
  // Where the manifest goes (its paths are relative to output_dir); empty:
  // output_dir/manifest.json. The CMake function writes one manifest per variant and merges them
  // with `shaderbake manifest`.
  std::filesystem::path manifest_path;
  ValidationOptions validation;
  int jobs = 0;  // 0: one per core
};

struct BuiltVariant {
  std::string name;  // "lite-glsl330"
  std::string vertex_file, fragment_file;
  std::size_t fragment_bytes = 0;
  bool from_cache = false;
  std::map<std::string, double> stage_ms;
};

struct BuildResult {
  std::vector<BuiltVariant> variants;
  double wall_ms = 0;
};

// The (scene, target) list of a variants file such as variants/variants.json.
std::optional<std::vector<VariantRequest>> load_variant_matrix(const std::filesystem::path& file,
                                                               Diagnostics& diags);

std::optional<BuildResult> build_variants(const std::vector<VariantRequest>& requests,
                                          const BuildOptions& options, Diagnostics& diags);

}  // namespace sb
