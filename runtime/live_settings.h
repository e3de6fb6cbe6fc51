// The settings a user changes while a variant runs (ray depth, shadows, glow, normal maps,
// colour mode) and the scene clock (time and pause). A setting the variant baked in cannot
// change: asking says so instead of silently doing nothing.
#ifndef SHADERBAKE_RUNTIME_LIVE_SETTINGS_H_
#define SHADERBAKE_RUNTIME_LIVE_SETTINGS_H_

#include <map>
#include <optional>
#include <string>

#include "runtime/limits.h"
#include "runtime/variant_manifest.h"

namespace sbrt {

enum class Setting { kDepth, kShadows, kGlow, kNormalMaps, kColorMode };

std::string depth_range();  // "1..8", as messages print it

// "depth" (or "max_depth"), "shadows", "glow", "normal_maps", "color_mode" -> Setting.
std::optional<Setting> setting_from_name(const std::string& name);
const char* setting_name(Setting s);     // "depth", "shadows", ...
const char* setting_uniform(Setting s);  // "cfg_depth", "cfg_shadows", ...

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
