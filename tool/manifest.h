// manifest.json: what a host needs to pick, check and run each variant.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "pipeline.h"
#include "scene.h"

namespace sb {

struct ManifestFile {
  std::string path;  // relative to the variant directory
  std::string sha256;
  std::size_t bytes = 0;
};

std::string sha256_hex(const std::string& data);

nlohmann::json manifest_variant_entry(const std::string& name, const Scene& scene, Target target,
                                      OptLevel opt, bool force_mediump,
                                      const CompiledVariant& v,
                                      const ManifestFile& vertex, const ManifestFile& fragment,
                                      const std::map<std::string, ManifestFile>& textures);

nlohmann::json manifest_document(const nlohmann::json& variants, const nlohmann::json& textures);

}  // namespace sb
