// JSON documents that remember where each value was written, so that an error in a scene
// can point at the user's line and column (nlohmann::json keeps no positions).
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/diagnostics.h"

namespace sb {

struct JsonDocument {
  std::string file;
  nlohmann::json root;
  std::map<std::string, SourceLoc> locations;  // JSON pointer ("/objects/3/radius") -> value

  // The location of the value at `pointer`, or of its nearest enclosing value.
  SourceLoc loc(const std::string& pointer) const;
};

std::optional<JsonDocument> parse_json(const std::string& text, const std::string& file,
                                       Diagnostics& diags);
std::optional<JsonDocument> load_json(const std::filesystem::path& path, Diagnostics& diags);

// The line and column (1-based) of a byte offset.
SourceLoc offset_to_loc(const std::string& text, std::size_t offset, const std::string& file);

}  // namespace sb
