#include "runtime/live_settings.h"

#include <algorithm>
#include <charconv>
#include <vector>

namespace sbrt {
namespace {

// "a, b or c".
template <typename Names>
std::string or_list(const Names& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += names[i];
  }
  return text;
}

std::string range_text(int lo, int hi) {
  return std::to_string(lo) + ".." + std::to_string(hi);
}

std::optional<int> parse_int(std::string_view raw) {
  int v = 0;
  const auto [end, ec] = std::from_chars(raw.data(), raw.data() + raw.size(), v);
  if (ec != std::errc() || end != raw.data() + raw.size()) return std::nullopt;
  return v;
}

// The value of `raw` for setting `info` (as `key` was written), or nullopt with *error.
std::optional<int> parse_value(const SettingInfo& info, const std::string& key,
                               const std::string& raw, std::string* error) {
  std::optional<int> v;
  switch (info.kind) {
    case SettingKind::kBool:
      if (raw == "on" || raw == "true" || raw == "1") return 1;
      if (raw == "off" || raw == "false" || raw == "0") return 0;
      *error = "setting \"" + key + "\" needs on/off, true/false or 1/0, got \"" + raw + "\"";
      return std::nullopt;
    case SettingKind::kNamed:
      for (int i = info.min; i <= info.max; ++i) {
        if (info.names[i] == raw) return i;
      }
      v = parse_int(raw);
      if (!v) {
        *error = unknown_value_message(info.setting, raw);
        return std::nullopt;
      }
      break;
    case SettingKind::kIntRange:
      v = parse_int(raw);
      if (!v) {
        *error = "setting \"" + key + "\" needs an integer in " + range_text(info.min, info.max) +
                 ", got \"" + raw + "\"";
        return std::nullopt;
      }
      break;
  }
  if (*v < info.min || *v > info.max) {
    *error = key + " must be in " + range_text(info.min, info.max) + ", got " + raw;
    return std::nullopt;
  }
  return v;
}

}  // namespace

const SettingInfo& setting_info(Setting s) {
  return kSettings[static_cast<std::size_t>(s)];
}

std::optional<Setting> setting_from_name(std::string_view name) {
  for (const SettingInfo& info : kSettings) {
    if (name == info.name || name == info.scene_key || (!info.alias.empty() && name == info.alias))
      return info.setting;
  }
  return std::nullopt;
}

std::optional<Setting> setting_from_uniform(std::string_view uniform) {
  for (const SettingInfo& info : kSettings) {
    if (uniform == info.uniform) return info.setting;
  }
  return std::nullopt;
}

const char* setting_name(Setting s) {
  return setting_info(s).name.data();
}

const char* setting_uniform(Setting s) {
  return setting_info(s).uniform.data();
}

std::string setting_names_text() {
  std::vector<std::string_view> names;
  for (const SettingInfo& info : kSettings) names.push_back(info.name);
  return or_list(names);
}

std::string_view color_mode_name(ColorMode m) {
  return kColorModeNames[static_cast<std::size_t>(m)];
}

std::optional<ColorMode> color_mode_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kColorModeNames.size(); ++i) {
    if (kColorModeNames[i] == name) return static_cast<ColorMode>(i);
  }
  return std::nullopt;
}

std::string color_mode_names_text() {
  return or_list(kColorModeNames);
}

std::string unknown_value_message(Setting s, std::string_view raw) {
  const SettingInfo& info = setting_info(s);
  std::vector<std::string_view> names;
  if (info.names) names.assign(info.names, info.names + info.max + 1);
  return "unknown " + std::string(info.label) + " \"" + std::string(raw) + "\" (expected " +
         or_list(names) + ")";
}

std::string depth_range() {
  const SettingInfo& depth = setting_info(Setting::kDepth);
  return range_text(depth.min, depth.max);
}

std::optional<SettingOverride> parse_setting_override(const std::string& text, std::string* error) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) {
    *error = "expected SETTING=VALUE, got \"" + text + "\"";
    return std::nullopt;
  }
  const std::string key = text.substr(0, eq), raw = text.substr(eq + 1);
  const auto s = setting_from_name(key);
  if (!s) {
    *error = "unknown setting \"" + key + "\" (expected " + setting_names_text() + ")";
    return std::nullopt;
  }
  const auto v = parse_value(setting_info(*s), key, raw, error);
  if (!v) return std::nullopt;
  return SettingOverride{*s, *v, key};
}

LiveSettings::LiveSettings(const ManifestVariant& variant) : variant_(variant.name) {
  for (const SettingInfo& info : kSettings) {
    const Setting s = info.setting;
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
    return std::string(setting_info(s).label) + " is baked into " + variant_ +
           " (not a live setting)";
  }
  const int v = value(s);
  std::string text(setting_info(s).label);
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
  const auto o = parse_setting_override(text, error);
  if (!o) return false;
  auto spec = specs_.find(o->setting);
  if (spec == specs_.end()) {
    *error = "cannot set " + o->key + ": " + describe(o->setting);
    return false;
  }
  // The variant's range may be narrower than the table's (a trace stack for depth 6).
  if (o->value < spec->second.min || o->value > spec->second.max) {
    *error = o->key + " must be in " + range_text(spec->second.min, spec->second.max) + ", got " +
             text.substr(text.find('=') + 1);
    return false;
  }
  values_[o->setting] = o->value;
  return true;
}

std::map<std::string, int> LiveSettings::uniforms() const {
  std::map<std::string, int> out;
  for (const auto& [s, v] : values_) out[setting_uniform(s)] = v;
  return out;
}

}  // namespace sbrt
