// The field self-test: every variant of a directory that this host can run, compiled, drawn at
// each of the manifest's views and compared with the build's reference images, written as one
// record (schema/field-record.schema.json) for `report --field` to merge with other hosts'.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "runtime/hosts/host_factory.h"

namespace sb {

struct SelftestOptions {
  std::filesystem::path dir;  // a variant directory
  sbrt::HostKind host = sbrt::HostKind::Osmesa;
  int frames = 5;  // timed frames per view after the first (the median is recorded)
};

// The record. nullopt when the manifest cannot be read (its lines, each
// "DIR/manifest.json:LINE:COL: error: ...", appended to *manifest_errors) or no context can be
// made (in diags). A variant that fails (a changed shader, a driver rejection, a GL error) is a
// "failed" entry with its log, never an error here.
std::optional<nlohmann::json> run_selftest(const SelftestOptions& options, Diagnostics& diags,
                                           std::vector<std::string>* manifest_errors);

// "osmesa", "egl-gles2", "egl-gles3": the record's host.context.
std::string context_name(sbrt::HostKind kind);

}  // namespace sb
