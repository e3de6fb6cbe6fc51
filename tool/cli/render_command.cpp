// `shaderbake render`: draws a baked shader under OSMesa and writes a PNG; or, given a variant
// directory, lets the runtime pick (or takes) a variant for an OSMesa or EGL host and draws it.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "core/fsutil.h"
#include "pipeline/bake.h"
#include "pipeline/source_map.h"
#include "render/render.h"
#include "runtime/hosts/egl_host.h"
#include "runtime/hosts/osmesa_host.h"
#include "runtime/tracer_program.h"
#include "runtime/variant_select.h"

namespace sb {
namespace {

struct RenderArgs {
  std::string shader;
  std::string scene;
  std::string vertex;
  std::string size = "800x600";
  std::string view;
  std::string camera;
  double time = 0.0;
  std::vector<std::string> sets;
  std::string output;
  int frames = 0;
  // Variant directories only.
  std::string variant;
  std::string host = "auto";
  std::string api;
};

int run_render(RenderArgs a) {
  Diagnostics diags;
  if (a.scene.empty()) {
    diags.error({}, "rendering a shader file needs --scene (a variant directory does not)");
    std::cerr << format_diagnostics(diags);
    return 1;
  }
  auto fail = [&](const std::string& message) {
    diags.error({}, message);
    std::cerr << format_diagnostics(diags);
    return 1;
  };
  auto scene = load_scene(a.scene, diags);
  if (!scene) {
    std::cerr << format_diagnostics(diags);
    return 1;
  }
  RenderRequest request;
  request.scene = &*scene;
  if (!parse_size(a.size, &request.width, &request.height)) {
    return fail(kSizeError);
  }
  std::string view_error;
  auto view = choose_view(*scene, a.view, a.camera, &view_error);
  if (!view) return fail(view_error);
  request.view = *view;
  request.time = a.time;
  request.frames = a.frames;
  for (const auto& s : a.sets) {
    std::string name, error;
    int value = 0;
    if (!parse_setting_override(s, &name, &value, &error)) return fail(error);
    request.settings[name] = value;
  }
  std::string error;
  auto frag = read_file(a.shader, &error);
  if (!frag) return fail(error);
  std::string map_error;
  request.fragment =
      load_mapped_source(a.shader, *frag, read_file(a.shader + ".map.json", &map_error));
  std::string vertex_path =
      a.vertex.empty() ? (default_shader_dir() / "quad.vert").string() : a.vertex;
  auto vert = read_file(vertex_path, &error);
  if (!vert) return fail(error);
  request.vertex = load_mapped_source(vertex_path, *vert, std::nullopt);
  auto result = render_osmesa(request, diags);
  if (!result) {
    std::cerr << format_diagnostics(diags);
    return 1;
  }
  if (!write_png_atomic(a.output, result->image, &error)) return fail(error);
  std::cout << "rendered " << a.output << " (" << request.width << "x" << request.height
            << ", OpenGL " << result->gl_version << "): compile+link " << result->compile_link_ms
            << " ms, first frame " << result->first_frame_ms << " ms";
  if (a.frames > 0)
    std::cout << ", frame " << result->frame_ms << " ms (median of " << a.frames << ")";
  std::cout << "\n";
  std::cerr << format_diagnostics(diags);
  return 0;
}

// A desktop (OSMesa) or ES (surfaceless EGL) context behind one interface.
struct RenderHost {
  std::unique_ptr<sbrt::OsmesaHost> osmesa;
  std::unique_ptr<sbrt::EglHost> egl;
  const sbrt::GlApi& gl() const { return osmesa ? osmesa->gl() : egl->gl(); }
  std::vector<uint8_t> read_rgba() const { return osmesa ? osmesa->read_rgba() : egl->read_rgba(); }
};

// The ES version to ask EGL for: Mesa refuses a context above MESA_GLES_VERSION_OVERRIDE, and
// gives ES 3.2 for a plain request.
int egl_es_major() {
  const char* cap = std::getenv("MESA_GLES_VERSION_OVERRIDE");
  return cap != nullptr && cap[0] == '2' ? 2 : 3;
}

// --host / --api / the forced variant's API -> "osmesa" or "egl"; "" with *error if unknown.
std::string pick_host(const RenderArgs& a, const sbrt::VariantManifest& m, std::string* error) {
  if (a.host != "auto" && a.host != "osmesa" && a.host != "egl") {
    *error = "--host must be auto, osmesa or egl, not \"" + a.host + "\"";
    return {};
  }
  if (!a.api.empty() && a.api != "gl" && a.api != "gles") {
    *error = "--api must be gl or gles, not \"" + a.api + "\"";
    return {};
  }
  if (a.host != "auto") {
    if ((a.host == "egl" && a.api == "gl") || (a.host == "osmesa" && a.api == "gles")) {
      *error = "--host " + a.host + " cannot give --api " + a.api;
      return {};
    }
    return a.host;
  }
  if (!a.api.empty()) return a.api == "gles" ? "egl" : "osmesa";
  const sbrt::ManifestVariant* forced = a.variant.empty() ? nullptr : m.find_variant(a.variant);
  return forced != nullptr && forced->host.es ? "egl" : "osmesa";
}

bool create_host(const std::string& kind, int width, int height, RenderHost* host,
                 std::string* error) {
  if (kind == "egl") {
    sbrt::EglOptions o;
    o.width = width;
    o.height = height;
    o.es_major = egl_es_major();
    host->egl = sbrt::EglHost::create(o, error);
    if (!host->egl) *error = "EGL: " + *error;
    return host->egl != nullptr;
  }
  // No version or profile request: Mesa then gives its highest compatibility context, or the
  // one MESA_GL_VERSION_OVERRIDE names (an explicit request above the override fails).
  sbrt::OsmesaOptions o;
  o.width = width;
  o.height = height;
  host->osmesa = sbrt::OsmesaHost::create(o, error);
  if (!host->osmesa) *error = "OSMesa: " + *error;
  return host->osmesa != nullptr;
}

// --scene for a directory: a scene file (its "name") or a scene name.
std::string scene_name(const std::string& scene, Diagnostics& diags, bool* ok) {
  *ok = true;
  if (scene.empty() || !std::filesystem::is_regular_file(scene)) return scene;
  auto loaded = load_scene(scene, diags);
  *ok = loaded.has_value();
  return loaded ? loaded->name : std::string();
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

int run_render_dir(const RenderArgs& a) {
  Diagnostics diags;
  auto fail = [&](const std::string& message) {
    if (!message.empty()) diags.error({}, message);
    std::cerr << format_diagnostics(diags);
    return 1;
  };
  int width = 0, height = 0;
  if (!parse_size(a.size, &width, &height)) return fail(kSizeError);
  std::vector<std::string> errors;
  auto manifest = sbrt::load_variant_manifest(a.shader, &errors);
  if (!manifest) {
    for (const auto& e : errors) std::cerr << e << "\n";
    return 1;
  }
  bool scene_ok = true;
  const std::string scene = scene_name(a.scene, diags, &scene_ok);
  if (!scene_ok) return fail("");
  std::string error;
  const std::string kind = pick_host(a, *manifest, &error);
  if (kind.empty()) return fail(error);
  RenderHost host;
  if (!create_host(kind, width, height, &host, &error)) return fail(error);
  const sbrt::GlApi& gl = host.gl();
  const sbrt::ContextInfo info = sbrt::query_context(gl);
  std::vector<std::string> log;
  const auto start = std::chrono::steady_clock::now();
  auto tracer = sbrt::TracerProgram::load(gl, *manifest, info, {scene, a.variant}, &log, &error);
  for (const auto& line : log) std::cerr << line << "\n";
  if (!tracer) {
    std::cerr << error << "\n";
    return 1;
  }
  std::cout << tracer->choice() << "\n";
  for (const auto& s : a.sets) {
    if (!tracer->settings().apply_override(s, &error)) return fail("--set " + s + ": " + error);
  }
  const std::string view_name = a.view.empty() ? "default" : a.view;
  const sbrt::ManifestView* view = tracer->variant().find_view(view_name);
  if (view == nullptr) {
    return fail("variant " + tracer->variant().name + " has no view \"" + view_name + "\"");
  }
  sbrt::ManifestView chosen = *view;
  if (!a.camera.empty()) {
    CameraView camera;
    if (!parse_camera(a.camera, &camera)) return fail(kCameraError);
    // World coordinates, as the scene file writes them; the variant's are relative to origin.
    chosen.position = glm::vec3(camera.position - tracer->variant().origin);
    chosen.target = glm::vec3(camera.target - tracer->variant().origin);
  }
  const sbrt::CameraBasis basis = sbrt::camera_from_view(chosen);
  tracer->draw(basis, a.time, width, height);
  gl.Finish();
  // llvmpipe generates the shader's machine code at the first draw, so that is timed apart.
  const double first_frame_ms = ms_since(start);
  std::vector<double> times;
  for (int i = 0; i < a.frames; ++i) {
    const auto t = std::chrono::steady_clock::now();
    tracer->draw(basis, a.time, width, height);
    gl.Finish();
    times.push_back(ms_since(t));
  }
  Image image;
  image.width = width;
  image.height = height;
  image.rgba = host.read_rgba();
  if (image.rgba.empty()) return fail("reading the frame back raised a GL error");
  if (!write_png_atomic(a.output, image, &error)) return fail(error);
  std::cout << "rendered " << a.output << " (" << width << "x" << height << ", " << info.version
            << "): compile+link " << tracer->compile_link_ms() << " ms, textures "
            << tracer->texture_ms() << " ms, first frame " << first_frame_ms << " ms";
  if (!times.empty()) {
    std::sort(times.begin(), times.end());
    std::cout << ", frame " << times[times.size() / 2] << " ms (median of " << times.size() << ")";
  }
  std::cout << "\n";
  return 0;
}

int run_render_any(const RenderArgs& a) {
  if (std::filesystem::is_directory(a.shader)) return run_render_dir(a);
  if (!a.variant.empty() || a.host != "auto" || !a.api.empty()) {
    std::cerr << "error: --variant, --host and --api need a variant directory, not a shader file\n";
    return 1;
  }
  return run_render(a);
}

}  // namespace

void register_render_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand(
      "render", "Render a baked shader, or the best variant of a variant directory, to a PNG");
  cmd->add_option("shader", args->shader,
                  "Baked fragment shader, or a variant directory (with manifest.json)")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--scene", args->scene,
                  "Scene file (needed for a shader; for a directory: which scene's variants)");
  cmd->add_option("--vertex", args->vertex, "Vertex shader (default: the master quad.vert)");
  cmd->add_option("--variant", args->variant, "Directory: render this variant, no ranking");
  cmd->add_option("--host", args->host,
                  "Directory: auto (OSMesa, or EGL for an ES variant), osmesa or egl")
      ->capture_default_str();
  cmd->add_option("--api", args->api, "Directory: gl (OSMesa) or gles (EGL)");
  cmd->add_option("--size", args->size, "Image size WxH")->capture_default_str();
  auto* view = cmd->add_option("--view", args->view, "A named view of the scene");
  cmd->add_option("--camera", args->camera, "Camera PX,PY,PZ:TX,TY,TZ")->excludes(view);
  cmd->add_option("--time", args->time, "Scene time in seconds")->check(finite_number());
  cmd->add_option("--set", args->sets, "Live setting, e.g. shadows=off, depth=3, color_mode=BRB");
  cmd->add_option("--frames", args->frames, "Extra frames to draw and time");
  cmd->add_option("-o,--output", args->output, "PNG to write")->required()->check(output_file());
  runners["render"] = [args] { return run_render_any(*args); };
}

}  // namespace sb
