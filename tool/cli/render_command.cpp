// `shaderbake render`: draws a baked shader under OSMesa and writes a PNG; or, given a variant
// directory, lets the runtime pick (or takes) a variant for an OSMesa or EGL host and draws it.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/cli_args.h"
#include "cli/command_context.h"
#include "cli/commands.h"
#include "core/fsutil.h"
#include "core/source_map.h"
#include "pipeline/bake.h"
#include "render/render.h"
#include "runtime/clock.h"
#include "runtime/hosts/host_factory.h"
#include "runtime/tracer_program.h"
#include "runtime/variant_select.h"

namespace sb {
namespace {

struct RenderArgs {
  std::string shader;
  std::string scene;
  std::string vertex;
  FrameArgs frame;
  std::string output;
  int frames = 0;
  // Variant directories only.
  std::string variant;
  std::string host = "auto";
  std::string api;
};

int run_render(const RenderArgs& a) {
  CommandContext ctx;
  if (a.scene.empty()) {
    return ctx.fail("rendering a shader file needs --scene (a variant directory does not)");
  }
  auto scene = load_scene(a.scene, ctx.diags);
  if (!scene) return ctx.fail("");
  RenderRequest request;
  request.scene = &*scene;
  std::string error;
  if (!resolve_size_and_view(*scene, a.frame, &request.width, &request.height, &request.view,
                             &error) ||
      !resolve_settings(a.frame, &request.settings, &error)) {
    return ctx.fail(error);
  }
  request.time = a.frame.time;
  request.frames = a.frames;
  std::string vertex_path =
      a.vertex.empty() ? (default_shader_dir() / "quad.vert").string() : a.vertex;
  if (!check_outputs_apart({a.shader, a.shader + ".map.json", a.scene, vertex_path}, {a.output},
                           &error)) {
    return ctx.fail(error);
  }
  auto frag = read_file(a.shader, &error);
  if (!frag) return ctx.fail(error);
  std::string map_error;
  request.fragment =
      load_mapped_source(a.shader, *frag, read_file(a.shader + ".map.json", &map_error));
  auto vert = read_file(vertex_path, &error);
  if (!vert) return ctx.fail(error);
  request.vertex = load_mapped_source(vertex_path, *vert, std::nullopt);
  // A shader whose geometry is a data texture reads the scene's tables from it: the bake
  // makes the same texture for every target, so it is baked again here.
  std::optional<BakedShader> baked;
  if (frag->find("sb_data") != std::string::npos) {
    baked = bake_scene(*scene, BakeOptions{default_shader_dir()}, ctx.diags);
    if (!baked) return ctx.fail("");
    request.data = &baked->data;
  }
  auto result = render_osmesa(request, ctx.diags);
  if (!result) return ctx.fail("");
  if (!write_png_atomic(a.output, result->image, &error)) return ctx.fail(error);
  std::cout << "rendered " << a.output << " (" << request.width << "x" << request.height
            << ", OpenGL " << result->gl_version << ", " << result->gl_renderer << "): textures "
            << result->texture_ms << " ms (generated, then the clock starts), "
            << "compile+link " << result->compile_link_ms << " ms, first frame "
            << result->first_frame_ms << " ms";
  if (a.frames > 0)
    std::cout << ", frame " << result->frame_ms << " ms (median of " << a.frames << ")";
  std::cout << "\n";
  ctx.report();
  return 0;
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

// "egl" or "osmesa" at width x height; null with *error when the context cannot be made.
std::unique_ptr<sbrt::OffscreenHost> open_host(const std::string& kind, int width, int height,
                                               std::string* error) {
  const sbrt::HostKind k =
      kind != "egl" ? sbrt::HostKind::Osmesa : sbrt::egl_kind_from_environment();
  return sbrt::create_host({k, width, height}, error);
}

// --scene for a directory: a scene file (its "name") or a scene name.
std::string scene_name(const std::string& scene, Diagnostics& diags, bool* ok) {
  *ok = true;
  std::error_code ec;
  if (scene.empty() || !std::filesystem::is_regular_file(scene, ec)) return scene;
  auto loaded = load_scene(scene, diags);
  *ok = loaded.has_value();
  return loaded ? loaded->name : std::string();
}

// --view (default: "default") among the variant's views, moved to --camera when given.
bool variant_view(const sbrt::ManifestVariant& variant, const FrameArgs& args,
                  sbrt::ManifestView* chosen, std::string* error) {
  const std::string view_name = args.view.empty() ? "default" : args.view;
  const sbrt::ManifestView* view = variant.find_view(view_name);
  if (view == nullptr) {
    *error = "variant " + variant.name + " has no view \"" + view_name + "\"";
    return false;
  }
  *chosen = *view;
  if (args.camera.empty()) return true;
  CameraView camera;
  if (!resolve_camera(args, &camera, error)) return false;
  // World coordinates, as the scene file writes them; the variant's are relative to origin.
  chosen->position = glm::vec3(camera.position - variant.origin);
  chosen->target = glm::vec3(camera.target - variant.origin);
  return true;
}

struct FrameTimes {
  double first_frame_ms = 0;  // from `start`, through the first frame
  std::vector<double> frame_ms;
};

// Draws the frame, then `frames` more, each timed. llvmpipe generates the shader's machine code
// at the first draw, so that one is timed apart.
FrameTimes draw_frames(const sbrt::GlApi& gl, sbrt::TracerProgram& tracer,
                       const sbrt::CameraBasis& basis, const RenderArgs& a, int width, int height,
                       sbrt::Clock::time_point start) {
  FrameTimes t;
  tracer.draw(basis, a.frame.time, width, height);
  gl.Finish();
  t.first_frame_ms = sbrt::ms_since(start);
  for (int i = 0; i < a.frames; ++i) {
    const auto frame_start = sbrt::Clock::now();
    tracer.draw(basis, a.frame.time, width, height);
    gl.Finish();
    t.frame_ms.push_back(sbrt::ms_since(frame_start));
  }
  return t;
}

// The files drawing from a variant directory reads: the manifest and every file it names,
// and the scene file when one is given.
std::vector<std::filesystem::path> manifest_files(const sbrt::VariantManifest& m,
                                                  const std::string& scene) {
  std::vector<std::filesystem::path> files{m.manifest_path};
  if (!scene.empty()) files.emplace_back(scene);
  for (const auto& t : m.textures) files.push_back(m.resolve(t.file.path));
  for (const auto& v : m.variants) {
    files.push_back(m.resolve(v.vertex.path));
    files.push_back(m.resolve(v.fragment.path));
  }
  return files;
}

int run_render_dir(const RenderArgs& a) {
  CommandContext ctx;
  int width = 0, height = 0;
  std::string error;
  if (!resolve_size(a.frame, &width, &height, &error)) return ctx.fail(error);
  std::vector<std::string> errors;
  auto manifest = sbrt::load_variant_manifest(a.shader, &errors);
  if (!manifest) {
    for (const auto& e : errors) std::cerr << e << "\n";
    return 1;
  }
  bool scene_ok = true;
  const std::string scene = scene_name(a.scene, ctx.diags, &scene_ok);
  if (!scene_ok) return ctx.fail("");
  if (!check_outputs_apart(manifest_files(*manifest, a.scene), {a.output}, &error)) {
    return ctx.fail(error);
  }
  const std::string kind = pick_host(a, *manifest, &error);
  if (kind.empty()) return ctx.fail(error);
  auto host = open_host(kind, width, height, &error);
  if (!host) return ctx.fail(error);
  const sbrt::GlApi& gl = host->gl();
  const sbrt::ContextInfo info = sbrt::query_context(gl);
  std::vector<std::string> log;
  const auto start = sbrt::Clock::now();
  auto tracer = sbrt::TracerProgram::load(gl, *manifest, info, {scene, a.variant}, &log, &error);
  for (const auto& line : log) std::cerr << line << "\n";
  if (!tracer) {
    std::cerr << error << "\n";
    return 1;
  }
  std::cout << tracer->choice() << "\n";
  for (const auto& s : a.frame.sets) {
    if (!tracer->settings().apply_override(s, &error)) return ctx.fail("--set " + s + ": " + error);
  }
  sbrt::ManifestView view;
  if (!variant_view(tracer->variant(), a.frame, &view, &error)) return ctx.fail(error);
  FrameTimes times =
      draw_frames(gl, *tracer, sbrt::camera_from_view(view), a, width, height, start);
  Image image;
  image.width = width;
  image.height = height;
  image.rgba = host->read_rgba();
  if (image.rgba.empty()) return ctx.fail("reading the frame back raised a GL error");
  if (!write_png_atomic(a.output, image, &error)) return ctx.fail(error);
  std::cout << "rendered " << a.output << " (" << width << "x" << height << ", " << info.version
            << "): compile+link " << tracer->compile_link_ms() << " ms, textures "
            << tracer->texture_ms() << " ms, first frame " << times.first_frame_ms << " ms";
  if (!times.frame_ms.empty()) {
    std::sort(times.frame_ms.begin(), times.frame_ms.end());
    std::cout << ", frame " << times.frame_ms[times.frame_ms.size() / 2] << " ms (median of "
              << times.frame_ms.size() << ")";
  }
  std::cout << "\n";
  return 0;
}

int run_render_any(const RenderArgs& a) {
  std::error_code ec;
  if (std::filesystem::is_directory(a.shader, ec)) return run_render_dir(a);
  if (!a.variant.empty() || a.host != "auto" || !a.api.empty()) {
    return CommandContext().fail(
        "--variant, --host and --api need a variant directory, not a shader file");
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
  add_frame_options(cmd, &args->frame);
  cmd->add_option("--frames", args->frames, "Extra frames to draw and time");
  cmd->add_option("-o,--output", args->output, "PNG to write")->required()->check(output_file());
  runners["render"] = [args] { return run_render_any(*args); };
}

}  // namespace sb
