#include "build/manifest.h"

#include <cstdio>

#include "core/json_source.h"
#include "core/limits.h"
#include "core/version.h"
#include "runtime/live_settings.h"
#include "runtime/variant_manifest.h"
#include "scene/scene_layout.h"

namespace sb {

// One hash for what the tool writes and what the runtime checks.
std::string sha256_hex(const std::string& data) {
  return sbrt::sha256_hex(data.data(), data.size());
}

namespace {

nlohmann::json file_entry(const ManifestFile& f) {
  return {{"path", f.path}, {"sha256", f.sha256}, {"bytes", f.bytes}};
}

nlohmann::json vec3_json(const glm::dvec3& v) {
  return {v.x, v.y, v.z};
}

// Each live setting by the table's kind: a bool, an int in a range (depth's up to the scene's
// "max") or an int naming one of the table's values.
nlohmann::json live_settings(const Scene& scene, const BakedShader& baked) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& name : baked.live_settings) {
    const auto which = sbrt::setting_from_uniform(name);
    if (!which) continue;  // the baker names its uniforms from the same table
    const sbrt::SettingInfo& info = sbrt::setting_info(*which);
    const int value = setting_state(scene.settings, *which).value;
    nlohmann::json e = {{"name", name}};
    switch (info.kind) {
      case sbrt::SettingKind::kBool:
        e.update({{"type", "bool"}, {"default", value != 0}});
        break;
      case sbrt::SettingKind::kIntRange: {
        const bool depth = *which == sbrt::Setting::kDepth;
        e.update({{"type", "int"},
                  {"default", value},
                  {"min", info.min},
                  {"max", depth ? scene.settings.max_depth_limit : info.max}});
        break;
      }
      case sbrt::SettingKind::kNamed:
        e.update({{"type", "int"},
                  {"default", value},
                  {"values", std::vector<std::string>(info.names, info.names + info.max + 1)}});
        break;
    }
    out.push_back(e);
  }
  return out;
}

nlohmann::json views_json(const Scene& scene) {
  nlohmann::json views = nlohmann::json::object();
  auto add = [&](const CameraView& v) {
    views[v.name] = {{"position", vec3_json(v.position)},
                     {"target", vec3_json(v.target)},
                     {"fov_y", v.fov_y_deg}};
  };
  add(scene.camera);
  for (const auto& v : scene.views) add(v);
  return views;
}

}  // namespace

nlohmann::json manifest_variant_entry(const std::string& name, const Scene& scene,
                                      const VariantRequest& request, const CompiledVariant& v,
                                      const ManifestFile& vertex, const ManifestFile& fragment,
                                      const std::map<std::string, ManifestFile>& textures,
                                      const ManifestFile* data) {
  const TargetInfo& info = target_info(request.target);
  const bool force_mediump = request.force_mediump;
  // A data texture needs float textures, and highp to address its texels.
  const bool has_data = data != nullptr && !v.baked.data.empty();
  nlohmann::json extensions = nlohmann::json::array();
  if (has_data && *info.float_texture_extension != '\0') {
    extensions.push_back(info.float_texture_extension);
  }
  nlohmann::json uniforms = nlohmann::json::array();
  for (const auto& u : v.baked.uniforms) {
    if (u.type != "sampler2D")
      uniforms.push_back({{"name", u.name}, {"type", u.type}, {"role", u.role}});
  }
  nlohmann::json samplers = nlohmann::json::array();
  for (const auto& s : v.baked.samplers) {
    samplers.push_back({{"name", s.uniform},
                        {"unit", s.unit},
                        {"texture", s.texture},
                        {"file", textures.at(s.texture).path}});
  }
  if (has_data) {
    samplers.push_back({{"name", v.baked.data.uniform},
                        {"unit", v.baked.data.unit},
                        {"texture", "data"},
                        {"file", data->path}});
  }
  char version[16];
  std::snprintf(version, sizeof version, "%d.%d", info.api_major, info.api_minor);
  return {{"name", name},
          {"scene", scene.name},
          {"target", info.name},
          {"host",
           {{"api", info.api},
            {"version", version},
            {"glsl", info.version},
            {"extensions", extensions},
            {"fragment_precision", !info.precision_block ? "default"
                                   : has_data            ? "highp"
                                   : force_mediump
                                       ? "mediump"
                                       : "highp when GL_FRAGMENT_PRECISION_HIGH, else mediump"}}},
          {"files", {{"vertex", file_entry(vertex)}, {"fragment", file_entry(fragment)}}},
          {"attributes", {{{"name", "a_pos"}, {"location", 0}, {"type", "vec2"}}}},
          {"uniforms", uniforms},
          {"samplers", samplers},
          {"live_settings", live_settings(scene, v.baked)},
          {"features", kept_features(v.baked)},
          {"max_depth", v.baked.max_depth},
          {"acceleration", {{"mode", v.baked.acceleration}, {"nodes", v.baked.bvh_nodes}}},
          {"views", views_json(scene)},
          {"origin", {scene.origin.x, scene.origin.y, scene.origin.z}},
          {"time_period", time_period(scene)},
          {"options",
           {{"opt", opt_level_name(request.opt)},
            {"precision", force_mediump ? "mediump" : "highp"},
            {"minified", request.minify}}}};
}

nlohmann::json manifest_document(const nlohmann::json& variants, const nlohmann::json& textures) {
  return {{"format", "shaderbake-manifest"},
          {"format_version", 1},
          {"tool", {{"name", "shaderbake"}, {"version", kVersion}}},
          {"textures", textures},
          {"variants", variants}};
}

std::optional<nlohmann::json> merge_manifests(const std::vector<std::filesystem::path>& parts,
                                              Diagnostics& diags) {
  std::map<std::string, nlohmann::json> variants;  // by name: deterministic order
  std::map<std::string, nlohmann::json> textures;  // by path
  for (const auto& part : parts) {
    auto doc = load_json(part, diags);
    if (!doc) return std::nullopt;
    const auto& root = doc->root;
    if (!root.is_object() || root.value("format", "") != "shaderbake-manifest" ||
        !root.contains("variants") || !root["variants"].is_array() || !root.contains("textures") ||
        !root["textures"].is_array()) {
      diags.error(doc->loc(""),
                  "not a shaderbake manifest (expected \"format\": "
                  "\"shaderbake-manifest\" with variants and textures)");
      return std::nullopt;
    }
    for (std::size_t i = 0; i < root["variants"].size(); ++i) {
      const auto& v = root["variants"][i];
      std::string ptr = "/variants/" + std::to_string(i);
      std::string name = v.is_object() && v.contains("name") && v["name"].is_string()
                             ? v["name"].get<std::string>()
                             : "";
      if (name.empty()) {
        diags.error(doc->loc(ptr), ptr + ": a variant without a name");
        return std::nullopt;
      }
      if (variants.size() == kMaxVariants) {
        diags.error(doc->loc(ptr),
                    ptr + ": more variants than the limit of " + std::to_string(kMaxVariants));
        return std::nullopt;
      }
      if (!variants.emplace(name, v).second) {
        diags.error(doc->loc(ptr + "/name"),
                    ptr + "/name: variant \"" + name + "\" is in more than one part");
        return std::nullopt;
      }
    }
    for (std::size_t i = 0; i < root["textures"].size(); ++i) {
      const auto& t = root["textures"][i];
      std::string ptr = "/textures/" + std::to_string(i);
      if (!t.is_object() || !t.contains("path") || !t["path"].is_string()) {
        diags.error(doc->loc(ptr), ptr + ": a texture without a path");
        return std::nullopt;
      }
      auto [it, inserted] = textures.emplace(t["path"].get<std::string>(), t);
      if (!inserted && it->second.value("sha256", "") != t.value("sha256", "")) {
        diags.error(doc->loc(ptr + "/sha256"),
                    ptr + "/sha256: texture " + it->first + " differs between parts");
        return std::nullopt;
      }
    }
  }
  nlohmann::json v = nlohmann::json::array(), t = nlohmann::json::array();
  for (auto& [name, entry] : variants) v.push_back(entry);
  for (auto& [path, entry] : textures) t.push_back(entry);
  return manifest_document(v, t);
}

}  // namespace sb
