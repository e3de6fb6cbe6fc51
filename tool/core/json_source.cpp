#include "core/json_source.h"

#include "core/fsutil.h"
#include "core/limits.h"
#include "runtime/json_text.h"

namespace sb {

SourceLoc offset_to_loc(const std::string& text, std::size_t offset, const std::string& file) {
  const sbrt::TextPosition at = sbrt::text_position(text, offset);
  return SourceLoc{file, at.line, at.column};
}

SourceLoc JsonDocument::loc(const std::string& pointer) const {
  std::string p = pointer;
  while (true) {
    auto it = locations.find(p);
    if (it != locations.end()) return it->second;
    if (p.empty()) return SourceLoc{file, 1, 1};
    p = p.substr(0, p.rfind('/'));
  }
}

std::optional<JsonDocument> parse_json(const std::string& text, const std::string& file,
                                       Diagnostics& diags) {
  sbrt::JsonSyntaxError error;
  auto parsed = sbrt::parse_located_json(text, sbrt::JsonLimits{}, &error);
  if (!parsed) {
    diags.error(offset_to_loc(text, error.offset, file), "invalid JSON: " + error.message);
    return std::nullopt;
  }
  JsonDocument doc;
  doc.file = file;
  doc.root = std::move(parsed->root);
  for (const auto& [pointer, at] : parsed->positions) {
    doc.locations.emplace_hint(doc.locations.end(), pointer, SourceLoc{file, at.line, at.column});
  }
  return doc;
}

std::optional<JsonDocument> load_json(const std::filesystem::path& path, Diagnostics& diags) {
  std::string error;
  auto text = read_file(path, &error);
  if (!text) {
    diags.error(SourceLoc{}, error);
    return std::nullopt;
  }
  return parse_json(*text, path.string(), diags);
}

}  // namespace sb
