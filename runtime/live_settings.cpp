#include "runtime/live_settings.h"

#include <algorithm>
#include <charconv>

namespace sbrt {
namespace {

constexpr Setting kAll[] = {Setting::kDepth, Setting::kShadows, Setting::kGlow,
                            Setting::kNormalMaps, Setting::kColorMode};

const char* display_name(Setting s) {
  return s == Setting::kColorMode    ? "colour mode"
         : s == Setting::kNormalMaps ? "normal maps"
                                     : setting_name(s);
}

}  // namespace

std::optional<Setting> setting_from_name(const std::string& name) {
  if (name == "depth" || name == "max_depth") return Setting::kDepth;
  if (name == "shadows") return Setting::kShadows;
  if (name == "glow") return Setting::kGlow;
  if (name == "normal_maps") return Setting::kNormalMaps;
  if (name == "color_mode" || name == "colour_mode") return Setting::kColorMode;
  return std::nullopt;
}

const char* setting_name(Setting s) {
  switch (s) {
    case Setting::kDepth:
      return "depth";
    case Setting::kShadows:
      return "shadows";
    case Setting::kGlow:
      return "glow";
    case Setting::kNormalMaps:
      return "normal_maps";
    case Setting::kColorMode:
      return "color_mode";
  }
  return "?";
}

std::string depth_range() {
  return std::to_string(kMinDepth) + ".." + std::to_string(kMaxDepth);
}

const char* setting_uniform(Setting s) {
  switch (s) {
    case Setting::kDepth:
      return "cfg_depth";
    case Setting::kShadows:
      return "cfg_shadows";
    case Setting::kGlow:
      return "cfg_glow";
    case Setting::kNormalMaps:
      return "cfg_normal_maps";
    case Setting::kColorMode:
      return "cfg_color_mode";
  }
  return "?";
}

LiveSettings::LiveSettings(const ManifestVariant& variant) : variant_(variant.name) {
  for (Setting s : kAll) {
    if (const ManifestSetting* spec = variant.find_setting(setting_uniform(s))) {
      specs_[s] = *spec;
      // The trace stack holds max_depth rays: a deeper setting could not be honoured.
      if (s == Setting::kDepth && variant.max_depth > 0) {
        specs_[s].max = std::min(specs_[s].max, variant.max_depth);
      }
      values_[s] = std::clamp(spec->default_value, specs_[s].min, specs_[s].max);
    }
  }
}

int LiveSettings::value(Setting s) const {
  auto it = values_.find(s);
  return it == values_.end() ? 0 : it->second;
}

std::string LiveSettings::describe(Setting s) const {
  auto spec = specs_.find(s);
  if (spec == specs_.end()) {
    return std::string(display_name(s)) + " is baked into " + variant_ + " (not a live setting)";
  }
  const int v = value(s);
  std::string text = display_name(s);
  if (spec->second.is_bool) return text + (v != 0 ? " on" : " off");
  const auto& names = spec->second.values;
  if (v >= 0 && static_cast<std::size_t>(v) < names.size()) return text + " " + names[v];
  return text + " " + std::to_string(v);
}

std::string LiveSettings::set(Setting s, int v) {
  auto spec = specs_.find(s);
  if (spec == specs_.end()) return describe(s);
  values_[s] = std::clamp(v, spec->second.min, spec->second.max);
  return describe(s);
}

std::string LiveSettings::toggle(Setting s) {
  return set(s, value(s) != 0 ? 0 : 1);
}

std::string LiveSettings::step(Setting s, int delta) {
  auto spec = specs_.find(s);
  if (spec == specs_.end()) return describe(s);
  if (!spec->second.values.empty()) {
    const int count = static_cast<int>(spec->second.values.size());
    return set(s, ((value(s) + delta) % count + count) % count);
  }
  return set(s, value(s) + delta);
}

bool LiveSettings::apply_override(const std::string& text, std::string* error) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) {
    *error = "expected SETTING=VALUE, got \"" + text + "\"";
    return false;
  }
  const std::string key = text.substr(0, eq), raw = text.substr(eq + 1);
  const auto s = setting_from_name(key);
  if (!s) {
    *error = "unknown setting \"" + key +
             "\" (expected depth, shadows, glow, normal_maps or color_mode)";
    return false;
  }
  auto spec = specs_.find(*s);
  if (spec == specs_.end()) {
    *error = "cannot set " + key + ": " + describe(*s);
    return false;
  }
  int v = 0;
  const auto& names = spec->second.values;
  if (auto it = std::find(names.begin(), names.end(), raw); it != names.end()) {
    v = static_cast<int>(it - names.begin());
  } else if (raw == "on" || raw == "true") {
    v = 1;
  } else if (raw == "off" || raw == "false") {
    v = 0;
  } else {
    const auto [end, ec] = std::from_chars(raw.data(), raw.data() + raw.size(), v);
    if (ec != std::errc() || end != raw.data() + raw.size()) {
      *error = "setting \"" + key + "\" needs " +
               (names.empty() ? std::string("an integer or on/off") : "one of its names") +
               ", got \"" + raw + "\"";
      return false;
    }
  }
  if (v < spec->second.min || v > spec->second.max) {
    *error = key + " must be in " + std::to_string(spec->second.min) + ".." +
             std::to_string(spec->second.max) + ", got " + raw;
    return false;
  }
  values_[*s] = v;
  return true;
}

std::map<std::string, int> LiveSettings::uniforms() const {
  std::map<std::string, int> out;
  for (const auto& [s, v] : values_) out[setting_uniform(s)] = v;
  return out;
}

}  // namespace sbrt
