// Shader text that keeps every line's origin (SourceText) and its source map as a file, so that
// a compiler error in baked code is reported where the user wrote it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"

namespace sb {

struct SourceLine {
  std::string text;
  SourceLoc origin;
};

struct SourceText {
  std::vector<SourceLine> lines;
  // Every file read, by the path that was read (canonical: symbolic links and "../" resolved
  // once, before the read) -> the sha256 of the bytes read. The depfile names these paths and
  // the cache keys these hashes, so neither reads a file a second time (build/cache.h).
  std::map<std::string, std::string> dependencies;

  std::string str() const;
  // The origin of 1-based output line `line` (column kept), for mapping compiler errors.
  SourceLoc origin(int line, int column = 0) const;
};

std::string source_map_json(const SourceText& text);
// Rebuilds SourceText from a shader and its map; lines without a map keep their own file.
SourceText load_mapped_source(const std::string& shader_path, const std::string& shader_text,
                              const std::optional<std::string>& map_json);

// Maps compiler messages ("ERROR: 0:12: ...", "0:12(5): error: ...") back to their origin.
// Returns true when at least one error line was recognised.
bool add_compiler_log(const std::string& log, const SourceText& source, Diagnostics& diags,
                      const std::string& prefix);

}  // namespace sb
