#include "devtools/selftest.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/fsutil.h"
#include "core/image.h"
#include "core/version.h"
#include "devtools/references.h"
#include "runtime/clock.h"
#include "runtime/gl_program.h"
#include "runtime/tracer_program.h"
#include "runtime/variant_manifest.h"
#include "runtime/variant_select.h"

namespace sb {
namespace {

using nlohmann::json;
using sbrt::Clock;
using sbrt::ms_since;

// The Mesa variables that pick the driver or cap the context: a record names them, since they
// make one machine several hosts.
std::string mesa_environment() {
  static const char* const kNames[] = {"GALLIUM_DRIVER",
                                       "LIBGL_ALWAYS_SOFTWARE",
                                       "MESA_GL_VERSION_OVERRIDE",
                                       "MESA_GLSL_VERSION_OVERRIDE",
                                       "MESA_GLES_VERSION_OVERRIDE",
                                       "MESA_LOADER_DRIVER_OVERRIDE"};
  std::string out;
  for (const char* name : kNames) {
    const char* value = std::getenv(name);
    if (value != nullptr) out += (out.empty() ? "" : " ") + std::string(name) + "=" + value;
  }
  return out.substr(0, 256);
}

json host_json(const sbrt::ContextInfo& info, const sbrt::VariantManifest& m, sbrt::HostKind kind) {
  json extensions = json::object();
  for (const auto& v : m.variants) {
    for (const auto& e : v.host.extensions) extensions[e] = sbrt::has_extension(info, e);
  }
  auto cut = [](const std::string& s) { return s.substr(0, 256); };
  json host = {{"context", context_name(kind)},
               {"renderer", cut(info.renderer)},
               {"vendor", cut(info.vendor)},
               {"version", cut(info.version)},
               {"shading_language_version", cut(info.glsl_version)},
               {"environment", mesa_environment()},
               {"extensions", extensions}};
  if (info.es) {  // query_context reads the precision formats on GLES only
    host["fragment_highp"] = {{"precision_bits", info.fragment_highp_bits},
                              {"range_log2", info.fragment_highp_range}};
    host["fragment_mediump"] = {{"precision_bits", info.fragment_mediump_bits},
                                {"range_log2", info.fragment_mediump_range}};
  }
  return host;
}

json failure(json entry, const std::string& stage, const std::string& log) {
  entry["status"] = "failed";
  entry["failure"] = {{"stage", stage}, {"log", log.substr(0, 16384)}};
  return entry;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// The view's pixels against its reference, when the build wrote one of this size.
void add_error(const sbrt::VariantManifest& m, const sbrt::ManifestVariant& v,
               const std::string& view, const Image& image, json* out) {
  const sbrt::ManifestReference* ref = m.find_reference(v.scene, view);
  if (ref == nullptr || ref->width != image.width || ref->height != image.height) return;
  std::string error;
  auto reference = read_png(m.resolve(ref->file.path), &error);
  if (!reference) return;
  auto diff = compare_images(image, *reference, 2, &error);
  if (!diff) return;
  (*out)["psnr_db"] = std::isinf(diff->psnr) ? json(nullptr) : json(diff->psnr);
  (*out)["over_2_255"] = diff->share_over;
  (*out)["max_diff"] = diff->max_diff;
}

struct Measured {
  json views = json::array();
  double first_frame_ms = 0;
  std::string error;  // a GL error while drawing or reading back
};

// Each view: one untimed-by-itself frame (the first one ends the first-frame clock), then
// `frames` timed ones, then the pixels.
Measured draw_views(sbrt::OffscreenHost& host, const sbrt::TracerProgram& tracer,
                    const sbrt::VariantManifest& m, int frames, Clock::time_point start) {
  Measured out;
  const sbrt::GlApi& gl = host.gl();
  const int w = host.width(), h = host.height();
  const sbrt::ManifestVariant& v = tracer.variant();
  for (std::size_t i = 0; i < v.views.size(); ++i) {
    const sbrt::CameraBasis basis = sbrt::camera_from_view(v.views[i]);
    tracer.draw(basis, 0.0, w, h);
    gl.Finish();
    if (i == 0) out.first_frame_ms = ms_since(start);
    std::vector<double> times;
    for (int f = 0; f < frames; ++f) {
      const auto frame_start = Clock::now();
      tracer.draw(basis, 0.0, w, h);
      gl.Finish();
      times.push_back(ms_since(frame_start));
    }
    Image image{w, h, host.read_rgba()};
    if (image.rgba.empty()) {
      out.error = "view " + v.views[i].name + ": reading the frame back raised a GL error";
      return out;
    }
    json view = {
        {"name", v.views[i].name}, {"width", w}, {"height", h}, {"median_frame_ms", median(times)}};
    add_error(m, v, v.views[i].name, image, &view);
    out.views.push_back(view);
  }
  return out;
}

std::string joined(const std::vector<std::string>& lines, const std::string& last) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out + last;
}

json run_variant(sbrt::OffscreenHost& host, const sbrt::ContextInfo& info,
                 const sbrt::VariantManifest& m, const sbrt::ManifestVariant& v, int frames) {
  json entry = {{"name", v.name}, {"scene", v.scene}, {"target", v.target}};
  const std::string lacks = sbrt::host_lacks(v, info);
  if (!lacks.empty()) {
    entry["status"] = "skipped";
    entry["why"] = lacks.substr(0, 256);
    return entry;
  }
  const std::string files = sbrt::check_variant_files(m, v);
  if (!files.empty()) return failure(entry, "files", files);
  std::vector<std::string> log;
  std::string error;
  const auto start = Clock::now();
  auto tracer = sbrt::TracerProgram::load(host.gl(), m, info, {"", v.name}, &log, &error);
  if (!tracer) {
    const std::string text = joined(log, error);
    // The link is tried only once both stages compiled (runtime/gl_program.cpp).
    const bool linked = text.find("program link info log") != std::string::npos;
    const bool rejected = text.find("rejected by the driver") != std::string::npos;
    return failure(entry, !rejected ? "setup" : linked ? "link" : "compile", text);
  }
  entry["compile_ms"] = tracer->compile_ms();
  entry["link_ms"] = tracer->link_ms();
  Measured measured = draw_views(host, *tracer, m, frames, start);
  if (!measured.error.empty()) return failure(entry, "draw", measured.error);
  entry["status"] = "ran";
  entry["first_frame_ms"] = measured.first_frame_ms;
  entry["views"] = measured.views;
  return entry;
}

}  // namespace

std::string context_name(sbrt::HostKind kind) {
  switch (kind) {
    case sbrt::HostKind::Osmesa:
      return "osmesa";
    case sbrt::HostKind::EglGles2:
      return "egl-gles2";
    case sbrt::HostKind::EglGles3:
      return "egl-gles3";
  }
  return "osmesa";
}

std::optional<json> run_selftest(const SelftestOptions& o, Diagnostics& diags,
                                 std::vector<std::string>* manifest_errors) {
  sbrt::ManifestCheck check;
  check.variant_files = false;  // each variant's own files: its failure entry
  auto m = sbrt::load_variant_manifest(o.dir, manifest_errors, check);
  if (!m) return std::nullopt;
  std::string error;
  auto manifest_text = read_file(m->manifest_path, &error);
  int width = kReferenceWidth, height = kReferenceHeight;
  if (!m->references.empty()) {
    width = m->references[0].width;
    height = m->references[0].height;
  }
  auto host = sbrt::create_host({o.host, width, height}, &error);
  if (!manifest_text || !host) {
    diags.error(SourceLoc{o.dir.string(), 0, 0}, error);
    return std::nullopt;
  }
  const sbrt::ContextInfo info = sbrt::query_context(host->gl());
  json variants = json::array();
  for (const auto& v : m->variants) variants.push_back(run_variant(*host, info, *m, v, o.frames));
  return json{{"format", "shaderbake-field-record"},
              {"format_version", 1},
              {"tool", {{"name", "shaderbake"}, {"version", kVersion}}},
              {"client", "native"},
              {"manifest",
               {{"sha256", sbrt::sha256_hex(manifest_text->data(), manifest_text->size())},
                {"tool_version", m->tool_version.substr(0, 64)}}},
              {"host", host_json(info, *m, o.host)},
              {"frames", o.frames},
              {"variants", variants}};
}

}  // namespace sb
