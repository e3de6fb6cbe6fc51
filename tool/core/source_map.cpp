#include "core/source_map.h"

#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

namespace sb {

std::string SourceText::str() const {
  std::string out;
  for (const auto& l : lines) {
    out += l.text;
    out += '\n';
  }
  return out;
}

SourceLoc SourceText::origin(int line, int column) const {
  if (line < 1 || line > static_cast<int>(lines.size())) return SourceLoc{};
  SourceLoc loc = lines[line - 1].origin;
  if (column > 0) loc.column = column;
  return loc;
}

std::string source_map_json(const SourceText& text) {
  nlohmann::json files = nlohmann::json::array();
  nlohmann::json lines = nlohmann::json::array();
  std::map<std::string, int> index;
  for (const auto& l : text.lines) {
    auto [it, inserted] = index.emplace(l.origin.file, static_cast<int>(index.size()));
    if (inserted) files.push_back(l.origin.file);
    lines.push_back({it->second, l.origin.line});
  }
  nlohmann::json doc = {{"version", 1}, {"files", files}, {"lines", lines}};
  return doc.dump() + "\n";
}

SourceText load_mapped_source(const std::string& shader_path, const std::string& shader_text,
                              const std::optional<std::string>& map_json) {
  SourceText out;
  std::istringstream in(shader_text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    out.lines.push_back({line, SourceLoc{shader_path, number, 0}});
  }
  if (!map_json) return out;
  auto doc = nlohmann::json::parse(*map_json, nullptr, false);
  if (doc.is_discarded() || !doc.contains("files") || !doc.contains("lines")) return out;
  const auto& files = doc["files"];
  const auto& lines = doc["lines"];
  if (!files.is_array() || !lines.is_array() || lines.size() != out.lines.size()) return out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto& entry = lines[i];
    if (!entry.is_array() || entry.size() != 2 || !entry[0].is_number_integer() ||
        !entry[1].is_number_integer()) {
      continue;
    }
    auto f = entry[0].get<std::size_t>();
    if (f < files.size() && files[f].is_string()) {
      out.lines[i].origin = SourceLoc{files[f].get<std::string>(), entry[1].get<int>(), 0};
    }
  }
  return out;
}

namespace {

// A line or column number from a compiler log; 0 (no location) when it does not fit an int.
int log_number(const std::string& digits) {
  if (digits.size() > 9) return 0;
  return std::stoi(digits);
}

// The 1-based column of glslang's quoted token in the line it names. glslang reports only a
// line ("ERROR: 0:12: 'foo' : undeclared identifier"), so the column is where the token occurs
// in that line when it occurs there exactly once; when it does not (no token, an empty one, one
// glslang rewrote, or several copies), column 1, so as never to point at the wrong copy.
int glslang_token_column(const std::string& message, const std::string& line_text) {
  if (message.size() < 2 || message[0] != '\'') return 1;
  const std::size_t close = message.find("' :", 1);
  if (close == std::string::npos || close == 1) return 1;
  const std::string token = message.substr(1, close - 1);
  const std::size_t first = line_text.find(token);
  if (first == std::string::npos || line_text.find(token, first + 1) != std::string::npos) {
    return 1;
  }
  return static_cast<int>(first) + 1;
}

// glslang's location: the origin of baked line `line`, with the token's column when the origin
// is a whole line copied from a shader file (column 0). A line generated from a scene value
// keeps that value's own line and column: the baked text is not what the user wrote there.
SourceLoc glslang_origin(const SourceText& source, int line, const std::string& message) {
  SourceLoc loc = source.origin(line);
  if (loc.file.empty() || loc.column > 0) return loc;
  loc.column = glslang_token_column(message, source.lines[line - 1].text);
  return loc;
}

}  // namespace

bool add_compiler_log(const std::string& log, const SourceText& source, Diagnostics& diags,
                      const std::string& prefix) {
  // glslang: "ERROR: 0:12: msg"; Mesa: "0:12(5): error: msg".
  static const std::regex kGlslang(R"(^(ERROR|WARNING): (\d+):(\d+): (.*)$)");
  static const std::regex kMesa(R"(^\d+:(\d+)\((\d+)\): (error|warning): (.*)$)");
  std::istringstream in(log);
  std::string line;
  bool any = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::smatch m;
    if (std::regex_match(line, m, kGlslang)) {
      Severity sev = m[1] == "ERROR" ? Severity::Error : Severity::Warning;
      diags.add({sev, glslang_origin(source, log_number(m[3]), m[4].str()), prefix + m[4].str()});
      any = any || sev == Severity::Error;
    } else if (std::regex_match(line, m, kMesa)) {
      Severity sev = m[3] == "error" ? Severity::Error : Severity::Warning;
      diags.add({sev, source.origin(log_number(m[1]), log_number(m[2])), prefix + m[4].str()});
      any = any || sev == Severity::Error;
    }
  }
  return any;
}

}  // namespace sb
