// manifest.json: what a host needs to pick, check and run each variant.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "build/variant.h"
#include "core/diagnostics.h"
#include "pipeline/pipeline.h"
#include "scene/scene.h"

namespace sb {

struct ManifestFile {
  std::string path;  // relative to the variant directory
  std::string sha256;
  std::size_t bytes = 0;
};

std::string sha256_hex(const std::string& data);

// The entry of one variant, built as `request` asks (target and options). `data` is the
// written data texture where the bake made one (else null).
nlohmann::json manifest_variant_entry(const std::string& name, const Scene& scene,
                                      const VariantRequest& request, const CompiledVariant& v,
                                      const ManifestFile& vertex, const ManifestFile& fragment,
                                      const std::map<std::string, ManifestFile>& textures,
                                      const ManifestFile* data);

nlohmann::json manifest_document(const nlohmann::json& variants, const nlohmann::json& textures);

// Merges manifests written for the same output directory (one per variant, as the CMake
// function writes them) into one: variants in name order, textures by path. A part that is not
// a shaderbake manifest, a variant named twice, or one texture path with two hashes is an error.
std::optional<nlohmann::json> merge_manifests(const std::vector<std::filesystem::path>& parts,
                                              Diagnostics& diags);

}  // namespace sb
