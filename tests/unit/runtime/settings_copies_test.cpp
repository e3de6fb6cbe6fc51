// The settings table (runtime/live_settings.h) is the one list of the live settings and the
// colour modes; the C++ places read it. The copies that cannot (the scene file's schema, the
// manifest's schema, the WebGL runtime's table and the web viewer's actions) are checked
// against it here, so that renaming or adding a setting or a colour mode without them fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "core/fsutil.h"
#include "runtime/live_settings.h"

namespace {

namespace fs = std::filesystem;
using sbrt::SettingKind;

std::string read_source(const char* path) {
  std::string error;
  auto text = sb::read_file(fs::path(SB_SOURCE_DIR) / path, &error);
  EXPECT_TRUE(text) << error;
  return text.value_or("");
}

// A kNamed setting's names, in its values' order.
std::vector<std::string> value_names(const sbrt::SettingInfo& info) {
  return {info.names, info.names + info.max + 1};
}

// Every match of `pattern`'s first group in `text`.
std::vector<std::string> all_matches(const std::string& text, const std::string& pattern) {
  std::vector<std::string> out;
  const std::regex re(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it) {
    out.push_back((*it)[1].str());
  }
  return out;
}

TEST(SettingsCopies, TheSceneSchemaHasEverySettingByItsKind) {
  const auto schema = nlohmann::json::parse(read_source("schema/scene.schema.json"));
  const auto& props = schema["properties"]["settings"]["properties"];
  std::set<std::string> in_schema, in_table;
  for (auto it = props.begin(); it != props.end(); ++it) in_schema.insert(it.key());
  for (const sbrt::SettingInfo& info : sbrt::kSettings) {
    const std::string key(info.scene_key);
    in_table.insert(key);
    ASSERT_TRUE(props.contains(key)) << key;
    const auto& value = props[key]["properties"]["value"];
    switch (info.kind) {
      case SettingKind::kBool:
        EXPECT_EQ(value, nlohmann::json({{"type", "boolean"}})) << key;
        break;
      case SettingKind::kIntRange:
        EXPECT_EQ(value["type"], "integer") << key;
        EXPECT_EQ(value["minimum"], info.min) << key;
        EXPECT_EQ(value["maximum"], info.max) << key;
        break;
      case SettingKind::kNamed:
        EXPECT_EQ(value["enum"], nlohmann::json(value_names(info))) << key;
        break;
    }
  }
  EXPECT_EQ(in_schema, in_table);
  // The depth's "max" lies in the depth's range too.
  const auto& max = props["max_depth"]["properties"]["max"];
  EXPECT_EQ(max["minimum"], sbrt::kMinDepth);
  EXPECT_EQ(max["maximum"], sbrt::kMaxDepth);
}

TEST(SettingsCopies, TheManifestSchemaNamesEveryUniform) {
  const auto schema = nlohmann::json::parse(read_source("schema/manifest.schema.json"));
  const auto& variant = schema["$defs"]["variant"]["properties"];
  std::vector<std::string> uniforms;
  for (const sbrt::SettingInfo& info : sbrt::kSettings) uniforms.emplace_back(info.uniform);
  EXPECT_EQ(variant["live_settings"]["items"]["properties"]["name"]["enum"],
            nlohmann::json(uniforms));
  const sbrt::SettingInfo& depth = sbrt::setting_info(sbrt::Setting::kDepth);
  EXPECT_EQ(variant["max_depth"]["minimum"], depth.min);
  EXPECT_EQ(variant["max_depth"]["maximum"], depth.max);
}

TEST(SettingsCopies, TheWebRuntimeHasEveryRowInOrder) {
  const std::string js = read_source("runtime/web/shaderbake.js");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(js, m, std::regex(R"(export const SETTINGS = \[([^;]*)\];)")))
      << "runtime/web/shaderbake.js lists the settings in export const SETTINGS = [...];";
  const std::string body = m[1].str();
  std::vector<std::string> in_js, in_table;
  const std::regex row(
      R"(\{name: '(\w+)', aliases: \[([^\]]*)\], uniform: '(\w+)', label: '([^']*)'\})");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), row); it != std::sregex_iterator();
       ++it) {
    in_js.push_back((*it)[1].str() + " [" + (*it)[2].str() + "] " + (*it)[3].str() + " " +
                    (*it)[4].str());
  }
  // Every row was read: no row in another shape was skipped.
  EXPECT_EQ(all_matches(body, R"((\{))").size(), in_js.size()) << body;
  for (const sbrt::SettingInfo& info : sbrt::kSettings) {
    std::vector<std::string> aliases;
    if (info.scene_key != info.name) aliases.push_back("'" + std::string(info.scene_key) + "'");
    if (!info.alias.empty()) aliases.push_back("'" + std::string(info.alias) + "'");
    std::string list;
    for (const auto& a : aliases) list += (list.empty() ? "" : ", ") + a;
    in_table.push_back(std::string(info.name) + " [" + list + "] " + std::string(info.uniform) +
                       " " + std::string(info.label));
  }
  EXPECT_EQ(in_js, in_table) << "runtime/web/shaderbake.js SETTINGS";
}

TEST(SettingsCopies, TheSceneFormatTablesListEveryRow) {
  const std::string doc = read_source("docs/scene-format.md");
  // | `max_depth` | ... | `int cfg_depth` |: each scene key with its uniform, in order.
  std::vector<std::string> in_doc, in_table;
  const std::regex setting_row(R"(\n\| `(\w+)` +\|[^\n]*\| `int (cfg_\w+)`)");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), setting_row);
       it != std::sregex_iterator(); ++it) {
    in_doc.push_back((*it)[1].str() + " " + (*it)[2].str());
  }
  for (const sbrt::SettingInfo& info : sbrt::kSettings) {
    in_table.push_back(std::string(info.scene_key) + " " + std::string(info.uniform));
  }
  EXPECT_EQ(in_doc, in_table) << "docs/scene-format.md's settings table";
  // | `BRB` | (b, r, b) | 1 |: each colour mode, its swizzle (its name) and its number.
  std::vector<std::string> modes_in_doc, modes;
  const std::regex mode_row(R"(\n\| `([A-Z]{3})` +\| \((\w), (\w), (\w)\) +\| (\d+) \|)");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), mode_row);
       it != std::sregex_iterator(); ++it) {
    const auto& r = *it;
    modes_in_doc.push_back(r[1].str() + " " + r[2].str() + r[3].str() + r[4].str() + " " +
                           r[5].str());
  }
  for (std::size_t i = 0; i < sbrt::kColorModeNames.size(); ++i) {
    std::string name(sbrt::kColorModeNames[i]), swizzle = name;
    for (char& c : swizzle) c = static_cast<char>(c - 'A' + 'a');
    modes.push_back(name + " " + swizzle + " " + std::to_string(i));
  }
  EXPECT_EQ(modes_in_doc, modes) << "docs/scene-format.md's colour-mode table";
}

TEST(SettingsCopies, TheWebViewerNamesSettingsByTheTable) {
  const std::string js = read_source("runtime/web/viewer.js");
  // The viewer takes uniforms and labels from SETTINGS: it spells none itself.
  EXPECT_TRUE(all_matches(js, R"((cfg_\w+))").empty()) << "runtime/web/viewer.js";
  // Its buttons and keys toggle the booleans and step the others, by the table's names.
  std::set<std::string> toggled, stepped, bools, others;
  for (const auto& n : all_matches(js, R"(toggle\('(\w+)'\))")) toggled.insert(n);
  for (const auto& n : all_matches(js, R"(step\('(\w+)', [+-]1\))")) stepped.insert(n);
  for (const sbrt::SettingInfo& info : sbrt::kSettings) {
    (info.kind == SettingKind::kBool ? bools : others).insert(std::string(info.name));
  }
  EXPECT_EQ(toggled, bools);
  EXPECT_EQ(stepped, others);
}

}  // namespace
