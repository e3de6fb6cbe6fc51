// Building variants: runs the pipeline for every (scene, target) in parallel, then writes the
// outputs, the textures and manifest.json atomically and in a fixed order (byte-identical
// whatever -j).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "build/variant.h"
#include "core/diagnostics.h"
#include "pipeline/pipeline.h"
#include "pipeline/target.h"
#include "store/action_cache.h"

namespace sb {

struct BuildOptions {
  std::filesystem::path output_dir;
  std::filesystem::path shader_dir;  // empty: the default master shader directory
  std::filesystem::path dump_dir;    // empty: no intermediates
  std::filesystem::path depfile;     // empty: none
  // The depfile's target as the build tool spells the output (gcc's -MT); empty: the manifest
  // path as given. Ninja compares it with its own spelling of the output.
  std::string depfile_target;
  std::filesystem::path cache_dir;   // empty: no cache (build/cache.h); unused with dump_dir
  store::ActionCache* remote_cache = nullptr;  // the shared cache under cache_dir, or none
  // Where the manifest goes (its paths are relative to output_dir); empty:
  // output_dir/manifest.json. The CMake function writes one manifest per variant and merges them
  // with `shaderbake manifest`.
  std::filesystem::path manifest_path;
  // Files the caller read besides the scenes and their includes (the variants file): no
  // output may be one of them.
  std::vector<std::filesystem::path> inputs;
  // Where each request was written (load_variant_matrix's `origins`), for errors about a
  // request; empty: errors name the scene file.
  std::vector<SourceLoc> origins;
  ValidationOptions validation;
  int jobs = 0;  // 0: one per core
};

struct BuiltVariant {
  std::string name;  // "lite-glsl330"
  std::string vertex_file, fragment_file;
  std::size_t fragment_bytes = 0;
  bool from_cache = false;
  bool from_remote = false;  // from the remote cache (from_cache too)
  std::map<std::string, double> stage_ms;
};

struct BuildResult {
  std::vector<BuiltVariant> variants;
  double wall_ms = 0;
};

// The (scene, target) list of a variants file such as variants/variants.json; `origins`, when
// given, gets each request's place in the file.
std::optional<std::vector<VariantRequest>> load_variant_matrix(
    const std::filesystem::path& file, Diagnostics& diags,
    std::vector<SourceLoc>* origins = nullptr);

std::optional<BuildResult> build_variants(const std::vector<VariantRequest>& requests,
                                          const BuildOptions& options, Diagnostics& diags);

}  // namespace sb
