// The first stage: resolves #include and the feature conditionals (#if SB_...) of the master
// shader, keeping for every output line the file and line it came from (the source map).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/source_map.h"

namespace sb {

// Feature flags decide `#if` blocks. Every identifier in an #if must be a known flag, so a
// typo is an error rather than a silently dropped block.
using FeatureFlags = std::map<std::string, bool>;

// Resolves `#include "sb:NAME"` to generated lines.
using VirtualInclude = std::function<std::optional<std::vector<SourceLine>>(const std::string&)>;

// `#include "NAME"` is resolved against the including file's folder and must stay inside the
// folder of `file` or one of `include_dirs` (no absolute paths, no "../" out of them, no
// symbolic link leading out), so that a shader cannot embed /etc/passwd in a baked output.
std::optional<SourceText> preprocess(const std::filesystem::path& file, const FeatureFlags& flags,
                                     const VirtualInclude& virtual_include, Diagnostics& diags,
                                     const std::vector<std::filesystem::path>& include_dirs = {});

}  // namespace sb
