// The settings table (runtime/live_settings.h) and the one --set parser that reads it, against
// values written out here.
#include "runtime/live_settings.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using sbrt::Setting;

TEST(LiveSettingsTable, RowsFollowTheEnumWithTheirNames) {
  struct Row {
    Setting setting;
    const char *name, *scene_key, *alias, *uniform, *label;
    sbrt::SettingKind kind;
    int min, max;
  };
  const Row expected[] = {
      {Setting::kDepth, "depth", "max_depth", "", "cfg_depth", "depth",
       sbrt::SettingKind::kIntRange, 1, 8},
      {Setting::kShadows, "shadows", "shadows", "", "cfg_shadows", "shadows",
       sbrt::SettingKind::kBool, 0, 1},
      {Setting::kGlow, "glow", "glow", "", "cfg_glow", "glow", sbrt::SettingKind::kBool, 0, 1},
      {Setting::kNormalMaps, "normal_maps", "normal_maps", "", "cfg_normal_maps", "normal maps",
       sbrt::SettingKind::kBool, 0, 1},
      {Setting::kColorMode, "color_mode", "color_mode", "colour_mode", "cfg_color_mode",
       "colour mode", sbrt::SettingKind::kNamed, 0, 4},
  };
  ASSERT_EQ(sbrt::kSettings.size(), std::size(expected));
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    const Row& want = expected[i];
    const sbrt::SettingInfo& got = sbrt::kSettings[i];
    EXPECT_EQ(got.setting, want.setting) << want.name;
    EXPECT_EQ(&sbrt::setting_info(want.setting), &got) << want.name;
    EXPECT_EQ(got.name, want.name);
    EXPECT_EQ(got.scene_key, want.scene_key);
    EXPECT_EQ(got.alias, want.alias);
    EXPECT_EQ(got.uniform, want.uniform);
    EXPECT_EQ(got.label, want.label);
    EXPECT_EQ(got.kind, want.kind) << want.name;
    EXPECT_EQ(got.min, want.min) << want.name;
    EXPECT_EQ(got.max, want.max) << want.name;
    EXPECT_EQ(got.names != nullptr, want.kind == sbrt::SettingKind::kNamed) << want.name;
    // Every uniform is cfg_ and the setting's name.
    EXPECT_EQ(std::string(got.uniform), "cfg_" + std::string(got.name));
    EXPECT_EQ(std::string(sbrt::setting_uniform(want.setting)), want.uniform);
    EXPECT_EQ(std::string(sbrt::setting_name(want.setting)), want.name);
  }
  EXPECT_EQ(sbrt::depth_range(), "1..8");
}

TEST(LiveSettingsTable, NamesScenesKeysAndAliasesFindTheirSetting) {
  EXPECT_EQ(sbrt::setting_from_name("depth"), Setting::kDepth);
  EXPECT_EQ(sbrt::setting_from_name("max_depth"), Setting::kDepth);
  EXPECT_EQ(sbrt::setting_from_name("shadows"), Setting::kShadows);
  EXPECT_EQ(sbrt::setting_from_name("glow"), Setting::kGlow);
  EXPECT_EQ(sbrt::setting_from_name("normal_maps"), Setting::kNormalMaps);
  EXPECT_EQ(sbrt::setting_from_name("color_mode"), Setting::kColorMode);
  EXPECT_EQ(sbrt::setting_from_name("colour_mode"), Setting::kColorMode);
  for (const char* other : {"", "Depth", "cfg_depth", "normal maps", "colour mode", "sparkle"}) {
    EXPECT_FALSE(sbrt::setting_from_name(other)) << other;
  }
  EXPECT_EQ(sbrt::setting_from_uniform("cfg_depth"), Setting::kDepth);
  EXPECT_EQ(sbrt::setting_from_uniform("cfg_color_mode"), Setting::kColorMode);
  EXPECT_FALSE(sbrt::setting_from_uniform("depth"));
  EXPECT_FALSE(sbrt::setting_from_uniform("cfg_colour_mode"));
}

TEST(LiveSettingsTable, ColourModesInTheEnumsOrder) {
  const char* names[] = {"RGB", "BRB", "BRR", "RBB", "GGR"};
  ASSERT_EQ(sbrt::kColorModeNames.size(), std::size(names));
  for (int i = 0; i < 5; ++i) {
    const auto mode = static_cast<sbrt::ColorMode>(i);
    EXPECT_EQ(sbrt::color_mode_name(mode), names[i]);
    EXPECT_EQ(sbrt::color_mode_from_name(names[i]), mode);
    EXPECT_EQ(sbrt::setting_info(Setting::kColorMode).names[i], names[i]);
  }
  EXPECT_EQ(static_cast<int>(sbrt::ColorMode::GGR), 4);
  EXPECT_FALSE(sbrt::color_mode_from_name("rgb"));
  EXPECT_FALSE(sbrt::color_mode_from_name("BGR"));
}

TEST(LiveSettingsTable, MessagesListEveryName) {
  EXPECT_EQ(sbrt::setting_names_text(), "depth, shadows, glow, normal_maps or color_mode");
  EXPECT_EQ(sbrt::color_mode_names_text(), "RGB, BRB, BRR, RBB or GGR");
  EXPECT_EQ(sbrt::unknown_value_message(Setting::kColorMode, "BGR"),
            "unknown colour mode \"BGR\" (expected RGB, BRB, BRR, RBB or GGR)");
}

// The setting and value of `text`, or its error.
std::string parsed(const std::string& text) {
  std::string error;
  const auto o = sbrt::parse_setting_override(text, &error);
  if (!o) return "error: " + error;
  return std::string(sbrt::setting_name(o->setting)) + " " + std::to_string(o->value) + " as " +
         o->key;
}

TEST(LiveSettingsTable, OneParserForEverySetByItsKind) {
  // Booleans: on/off, true/false, 1/0 and nothing else.
  EXPECT_EQ(parsed("shadows=off"), "shadows 0 as shadows");
  EXPECT_EQ(parsed("shadows=true"), "shadows 1 as shadows");
  EXPECT_EQ(parsed("glow=0"), "glow 0 as glow");
  EXPECT_EQ(parsed("normal_maps=on"), "normal_maps 1 as normal_maps");
  EXPECT_EQ(parsed("shadows=5"),
            "error: setting \"shadows\" needs on/off, true/false or 1/0, got \"5\"");
  // The depth: an integer in its range, under its name or the scene file's key.
  EXPECT_EQ(parsed("depth=3"), "depth 3 as depth");
  EXPECT_EQ(parsed("max_depth=8"), "depth 8 as max_depth");
  EXPECT_EQ(parsed("depth=9"), "error: depth must be in 1..8, got 9");
  EXPECT_EQ(parsed("depth=0"), "error: depth must be in 1..8, got 0");
  EXPECT_EQ(parsed("depth=on"), "error: setting \"depth\" needs an integer in 1..8, got \"on\"");
  EXPECT_EQ(parsed("depth=+3"), "error: setting \"depth\" needs an integer in 1..8, got \"+3\"");
  EXPECT_EQ(parsed("depth="), "error: setting \"depth\" needs an integer in 1..8, got \"\"");
  // The colour mode: a name, or its number.
  EXPECT_EQ(parsed("color_mode=BRB"), "color_mode 1 as color_mode");
  EXPECT_EQ(parsed("colour_mode=GGR"), "color_mode 4 as colour_mode");
  EXPECT_EQ(parsed("color_mode=2"), "color_mode 2 as color_mode");
  EXPECT_EQ(parsed("color_mode=5"), "error: color_mode must be in 0..4, got 5");
  EXPECT_EQ(parsed("color_mode=brb"),
            "error: unknown colour mode \"brb\" (expected RGB, BRB, BRR, RBB or GGR)");
  // The setting itself.
  EXPECT_EQ(parsed("sparkle=1"),
            "error: unknown setting \"sparkle\" (expected depth, shadows, glow, normal_maps or "
            "color_mode)");
  EXPECT_EQ(parsed("cfg_depth=3"),
            "error: unknown setting \"cfg_depth\" (expected depth, shadows, glow, normal_maps or "
            "color_mode)");
  EXPECT_EQ(parsed("depth"), "error: expected SETTING=VALUE, got \"depth\"");
}

}  // namespace
