#include "pipeline/source_map.h"

#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

namespace sb {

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
      diags.add({sev, source.origin(std::stoi(m[3])), prefix + m[4].str()});
      any = any || sev == Severity::Error;
    } else if (std::regex_match(line, m, kMesa)) {
      Severity sev = m[3] == "error" ? Severity::Error : Severity::Warning;
      diags.add({sev, source.origin(std::stoi(m[1]), std::stoi(m[2])), prefix + m[4].str()});
      any = any || sev == Severity::Error;
    }
  }
  return any;
}

}  // namespace sb
