// The live settings and the colour modes are named in C++ (runtime/live_settings.h,
// scene/scene.h) and again outside it: the scene file's schema, the WebGL runtime's uniform
// map. Each copy outside C++ is checked against the C++ names here, so that renaming or adding
// a setting or a colour mode without them fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "core/fsutil.h"
#include "runtime/limits.h"
#include "runtime/live_settings.h"
#include "scene/scene.h"

namespace {

namespace fs = std::filesystem;
using sbrt::Setting;

constexpr Setting kSettings[] = {Setting::kDepth, Setting::kShadows, Setting::kGlow,
                                 Setting::kNormalMaps, Setting::kColorMode};

std::string read_source(const char* path) {
  std::string error;
  auto text = sb::read_file(fs::path(SB_SOURCE_DIR) / path, &error);
  EXPECT_TRUE(text) << error;
  return text.value_or("");
}

TEST(SettingsCopies, EveryNameFindsItsSettingAndUniform) {
  for (Setting s : kSettings) {
    EXPECT_EQ(sbrt::setting_from_name(sbrt::setting_name(s)), s) << sbrt::setting_name(s);
    EXPECT_EQ(std::string(sbrt::setting_uniform(s)), std::string("cfg_") + sbrt::setting_name(s));
  }
}

TEST(SettingsCopies, TheSceneSchemaNamesEverySetting) {
  const auto schema = nlohmann::json::parse(read_source("schema/scene.schema.json"));
  const auto& props = schema["properties"]["settings"]["properties"];
  std::vector<std::string> in_schema, in_cpp;
  for (auto it = props.begin(); it != props.end(); ++it) in_schema.push_back(it.key());
  // The scene file spells depth "max_depth", the name setting_from_name takes as well.
  for (Setting s : kSettings) {
    in_cpp.push_back(s == Setting::kDepth ? "max_depth" : sbrt::setting_name(s));
  }
  std::sort(in_schema.begin(), in_schema.end());
  std::sort(in_cpp.begin(), in_cpp.end());
  EXPECT_EQ(in_schema, in_cpp);
  EXPECT_EQ(sbrt::setting_from_name("max_depth"), Setting::kDepth);
  const auto& depth = props["max_depth"]["properties"]["value"];
  EXPECT_EQ(depth["minimum"], sbrt::kMinDepth);
  EXPECT_EQ(depth["maximum"], sbrt::kMaxDepth);
}

TEST(SettingsCopies, TheSceneSchemaNamesEveryColourModeInOrder) {
  const auto schema = nlohmann::json::parse(read_source("schema/scene.schema.json"));
  const auto& names =
      schema["properties"]["settings"]["properties"]["color_mode"]["properties"]["value"]["enum"];
  // The enum's values run from 0 to its last, GGR; the shader's cfg_color_mode takes them.
  std::vector<std::string> in_cpp;
  for (int i = 0; i <= static_cast<int>(sb::ColorMode::GGR); ++i) {
    const auto mode = static_cast<sb::ColorMode>(i);
    in_cpp.push_back(std::string(sb::color_mode_name(mode)));
    EXPECT_EQ(sb::color_mode_from_name(in_cpp.back()), mode) << in_cpp.back();
  }
  EXPECT_EQ(names.get<std::vector<std::string>>(), in_cpp);
  EXPECT_FALSE(sb::color_mode_from_name("XYZ"));
}

TEST(SettingsCopies, TheWebRuntimeMapsEverySettingToItsUniform) {
  const std::string js = read_source("runtime/web/shaderbake.js");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(js, m, std::regex(R"(SETTING_UNIFORMS = \{([^}]*)\})")));
  std::map<std::string, std::string> in_js, in_cpp;
  const std::string body = m[1].str();
  const std::regex entry(R"((\w+): '(\w+)')");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), entry);
       it != std::sregex_iterator(); ++it) {
    in_js[(*it)[1].str()] = (*it)[2].str();
  }
  for (Setting s : kSettings) in_cpp[sbrt::setting_name(s)] = sbrt::setting_uniform(s);
  EXPECT_EQ(in_js, in_cpp) << "runtime/web/shaderbake.js SETTING_UNIFORMS";
}

}  // namespace
