// The settings a user changes while a variant runs (ray depth, shadows, glow, normal maps,
// colour mode) and the scene clock (time and pause). A setting the variant baked in cannot
// change: asking says so instead of silently doing nothing.
//
// The table below is the one list of the settings and of the colour modes: the scene parser,
// the baker, the manifest, the reference, `render --set` and the viewer read it. The copies
// outside C++ (runtime/web/*.js, schema/*.json) are checked against it by
// tests/unit/runtime/settings_copies_test.cpp.
#ifndef SHADERBAKE_RUNTIME_LIVE_SETTINGS_H_
#define SHADERBAKE_RUNTIME_LIVE_SETTINGS_H_

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "runtime/limits.h"
#include "runtime/variant_manifest.h"

namespace sbrt {

enum class Setting { kDepth, kShadows, kGlow, kNormalMaps, kColorMode };

// The colour modes, numbered as cfg_color_mode takes them. A name read in lower case is the
// swizzle the shader applies to the colour (BRB: c.brb).
enum class ColorMode { RGB, BRB, BRR, RBB, GGR };
inline constexpr std::array<std::string_view, 5> kColorModeNames = {"RGB", "BRB", "BRR", "RBB",
                                                                    "GGR"};

enum class SettingKind {
  kBool,      // 0 or 1; --set takes on/off, true/false, 1/0
  kIntRange,  // an integer in min..max
  kNamed,     // an index into names (min 0, max its last)
};

struct SettingInfo {
  Setting setting;
  std::string_view name;       // --set, the viewers and the web page's set=: "depth"
  std::string_view scene_key;  // the scene file's "settings" key: "max_depth"
  std::string_view alias;      // another spelling --set takes ("colour_mode"), or ""
  std::string_view uniform;    // the baked shader's uniform: "cfg_depth"
  std::string_view label;      // what messages print: "depth", "normal maps", "colour mode"
  SettingKind kind;
  int min, max;
  const std::string_view* names;  // kNamed: max + 1 names, value i is names[i]; else nullptr
};

// In the enum's order.
inline constexpr std::array<SettingInfo, 5> kSettings = {{
    {Setting::kDepth, "depth", "max_depth", "", "cfg_depth", "depth", SettingKind::kIntRange,
     kMinDepth, kMaxDepth, nullptr},
    {Setting::kShadows, "shadows", "shadows", "", "cfg_shadows", "shadows", SettingKind::kBool, 0,
     1, nullptr},
    {Setting::kGlow, "glow", "glow", "", "cfg_glow", "glow", SettingKind::kBool, 0, 1, nullptr},
    {Setting::kNormalMaps, "normal_maps", "normal_maps", "", "cfg_normal_maps", "normal maps",
     SettingKind::kBool, 0, 1, nullptr},
    {Setting::kColorMode, "color_mode", "color_mode", "colour_mode", "cfg_color_mode",
     "colour mode", SettingKind::kNamed, 0, static_cast<int>(kColorModeNames.size()) - 1,
     kColorModeNames.data()},
}};

const SettingInfo& setting_info(Setting s);
// The name, the scene key or the alias ("depth", "max_depth", "colour_mode", ...) -> Setting.
std::optional<Setting> setting_from_name(std::string_view name);
std::optional<Setting> setting_from_uniform(std::string_view uniform);  // "cfg_glow" -> kGlow
const char* setting_name(Setting s);                                    // "depth", "shadows", ...
const char* setting_uniform(Setting s);  // "cfg_depth", "cfg_shadows", ...
std::string setting_names_text();        // "depth, shadows, glow, normal_maps or color_mode"

std::string_view color_mode_name(ColorMode m);  // "BRB"
std::optional<ColorMode> color_mode_from_name(std::string_view name);
std::string color_mode_names_text();  // "RGB, BRB, BRR, RBB or GGR"

// "unknown colour mode \"XYZ\" (expected RGB, BRB, BRR, RBB or GGR)", for a kNamed setting.
std::string unknown_value_message(Setting s, std::string_view raw);

std::string depth_range();  // "1..8", as messages print it

// Parses "shadows=off", "depth=3", "color_mode=BRB" by the table alone (the one --set parser:
// the viewers' and `render`'s): the setting and its value, or nullopt with *error. *key is
// the name as written, for messages.
struct SettingOverride {
  Setting setting;
  int value;
  std::string key;
};
std::optional<SettingOverride> parse_setting_override(const std::string& text, std::string* error);

class LiveSettings {
 public:
  LiveSettings() = default;
  // Starts from the manifest's defaults for this variant.
  explicit LiveSettings(const ManifestVariant& variant);

  bool is_live(Setting s) const { return specs_.count(s) != 0; }
  int value(Setting s) const;
  // "depth 5", "shadows on", "colour mode BRB".
  std::string describe(Setting s) const;

  // Each returns the line to echo: the new value, or why nothing changed.
  std::string set(Setting s, int value);
  std::string toggle(Setting s);           // booleans
  std::string step(Setting s, int delta);  // depth: clamped to its range; colour mode: wraps

  // Parses "shadows=off", "depth=3", "color_mode=BRB" and applies it; false with *error when
  // the text, the value or the setting (baked into the variant) is not acceptable.
  bool apply_override(const std::string& text, std::string* error);

  // The uniforms to set each frame: cfg_* name -> value, live settings only.
  std::map<std::string, int> uniforms() const;

 private:
  std::string variant_;
  std::map<Setting, ManifestSetting> specs_;
  std::map<Setting, int> values_;
};

// Scene time in seconds; advance() does nothing while paused.
struct SceneClock {
  double time = 0.0;
  bool paused = false;
  void advance(double seconds) {
    if (!paused) time += seconds;
  }
};

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_LIVE_SETTINGS_H_
