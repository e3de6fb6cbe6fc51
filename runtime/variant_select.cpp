#include "runtime/variant_select.h"

#include <algorithm>
#include <cstdio>

namespace sbrt {
namespace {

int host_glsl(const ContextInfo& info) {
  return info.glsl_major * 100 + info.glsl_minor;
}

bool version_at_least(const ContextInfo& info, int major, int minor) {
  return info.major > major || (info.major == major && info.minor >= minor);
}

std::string glsl_name(int version, bool es) {
  char text[32];
  std::snprintf(text, sizeof text, "%s%d.%02d", es ? "GLSL ES " : "GLSL ", version / 100,
                version % 100);
  return text;
}

std::string api_name(bool es, int major, int minor) {
  return std::string(es ? "OpenGL ES " : "OpenGL ") + std::to_string(major) + "." +
         std::to_string(minor);
}

// The #version line's words as GL 4.3's list spells them: "120", "330 core"/"330", "300 es".
bool glsl_listed(const ContextInfo& info, int glsl, bool es) {
  const std::string number = std::to_string(glsl);
  for (const auto& v : info.glsl_versions) {
    if (es ? v == number + " es"
           : (v == number || v == number + " core" || v == number + " compatibility")) {
      return true;
    }
  }
  return false;
}

}  // namespace

std::string describe_host(const ContextInfo& info) {
  if (info.major == 0) {
    return "unrecognised GL_VERSION \"" + info.version + "\" / GL_SHADING_LANGUAGE_VERSION \"" +
           info.glsl_version + "\"";
  }
  std::string text = api_name(info.es, info.major, info.minor);
  if (!info.es && info.core_profile) text += " core profile";
  text += ", " + glsl_name(host_glsl(info), info.es);
  if (info.es) text += info.fragment_highp ? ", fragment highp" : ", fragment mediump only";
  return text;
}

std::string host_lacks(const ManifestVariant& variant, const ContextInfo& info) {
  const HostRequirement& need = variant.host;
  if (info.major == 0) return "the host's GL version strings are unrecognised";
  if (need.es != info.es) {
    return std::string("needs ") + (need.es ? "OpenGL ES" : "desktop OpenGL") + ", the host is " +
           (info.es ? "OpenGL ES" : "desktop OpenGL");
  }
  std::vector<std::string> missing;
  if (!version_at_least(info, need.major, need.minor)) {
    missing.push_back(api_name(need.es, need.major, need.minor));
  }
  if (host_glsl(info) < need.glsl) missing.push_back(glsl_name(need.glsl, need.es));
  if (!missing.empty()) {
    std::string text = "needs " + missing[0];
    for (std::size_t i = 1; i < missing.size(); ++i) text += " and " + missing[i];
    return text;
  }
  if (!info.es && info.core_profile && need.glsl < 140) {
    return "a core profile cannot run " + glsl_name(need.glsl, false) +
           " (it is compatibility-only)";
  }
  if (!info.glsl_versions.empty() && !glsl_listed(info, need.glsl, need.es)) {
    return "the driver does not list #version " + std::to_string(need.glsl) +
           (need.es ? " es" : "") + " among its GLSL versions";
  }
  for (const auto& ext : need.extensions) {
    if (!has_extension(info, ext)) return "needs " + ext;
  }
  // A data texture's addresses need highp: such a variant does not fall back to mediump.
  if (need.es && need.fragment_precision == "highp" && !info.fragment_highp) {
    return "needs highp in fragment shaders (its geometry is a data texture)";
  }
  return {};
}

VariantRanking rank_variants(const std::vector<const ManifestVariant*>& candidates,
                             const ContextInfo& info) {
  VariantRanking ranking;
  for (const ManifestVariant* v : candidates) {
    std::string lacks = host_lacks(*v, info);
    if (lacks.empty()) {
      ranking.runnable.push_back({v, "host " + describe_host(info)});
    } else {
      ranking.rejected.push_back({v, std::move(lacks)});
    }
  }
  // Stable: variants with the same #version keep the manifest's order.
  std::stable_sort(ranking.runnable.begin(), ranking.runnable.end(),
                   [](const RankedVariant& a, const RankedVariant& b) {
                     return a.variant->host.glsl > b.variant->host.glsl;
                   });
  return ranking;
}

std::vector<const ManifestVariant*> variants_of_scene(const VariantManifest& manifest,
                                                      const std::string& scene) {
  std::vector<const ManifestVariant*> out;
  for (const auto& v : manifest.variants) {
    if (scene.empty() || v.scene == scene) out.push_back(&v);
  }
  return out;
}

}  // namespace sbrt
