// The source map of a baked shader: for every line, the file and line it came from, so that
// a compiler error in baked code is reported where the user wrote it.
#pragma once

#include <optional>
#include <string>

#include "core/diagnostics.h"
#include "pipeline/preprocess.h"

namespace sb {

std::string source_map_json(const SourceText& text);
// Rebuilds SourceText from a shader and its map; lines without a map keep their own file.
SourceText load_mapped_source(const std::string& shader_path, const std::string& shader_text,
                              const std::optional<std::string>& map_json);

// Maps compiler messages ("ERROR: 0:12: ...", "0:12(5): error: ...") back to their origin.
// Returns true when at least one error line was recognised.
bool add_compiler_log(const std::string& log, const SourceText& source, Diagnostics& diags,
                      const std::string& prefix);

}  // namespace sb
