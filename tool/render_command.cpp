// `shaderbake render`: draws a baked shader under OSMesa and writes a PNG.
#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>

#include "bake.h"
#include "commands.h"
#include "fsutil.h"
#include "render.h"
#include "source_map.h"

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
};

bool parse_size(const std::string& s, int* w, int* h) {
  char x = 0;
  std::istringstream in(s);
  return (in >> *w >> x >> *h) && x == 'x' && in.eof() && *w > 0 && *h > 0 && *w <= 8192 &&
         *h <= 8192;
}

bool parse_camera(const std::string& s, CameraView* view) {
  std::replace(const_cast<std::string&>(s).begin(), const_cast<std::string&>(s).end(), ':', ',');
  std::istringstream in(s);
  double v[6];
  char comma = 0;
  for (int i = 0; i < 6; ++i) {
    if (!(in >> v[i])) return false;
    if (i < 5 && !(in >> comma && comma == ',')) return false;
  }
  view->position = {v[0], v[1], v[2]};
  view->target = {v[3], v[4], v[5]};
  return in.eof() || (in >> std::ws).eof();
}

int run_render(RenderArgs a) {
  Diagnostics diags;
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
    return fail("--size must be WxH, e.g. 800x600");
  }
  request.view = scene->camera;
  if (!a.view.empty()) {
    const CameraView* v = scene->find_view(a.view);
    if (!v) return fail("the scene has no view \"" + a.view + "\"");
    request.view = *v;
  }
  if (!a.camera.empty() && !parse_camera(a.camera, &request.view)) {
    return fail("--camera must be PX,PY,PZ:TX,TY,TZ");
  }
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
  request.fragment = load_mapped_source(a.shader, *frag, read_file(a.shader + ".map.json", &map_error));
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
            << ", OpenGL " << result->gl_version << "): compile+link "
            << result->compile_link_ms << " ms, first frame " << result->first_frame_ms << " ms";
  if (a.frames > 0) std::cout << ", frame " << result->frame_ms << " ms (median of " << a.frames << ")";
  std::cout << "\n";
  std::cerr << format_diagnostics(diags);
  return 0;
}

}  // namespace

void register_render_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Render a baked shader under OSMesa to a PNG");
  cmd->add_option("shader", args->shader, "Baked fragment shader")->required()->check(CLI::ExistingFile);
  cmd->add_option("--scene", args->scene, "Scene file (textures, views, live settings)")->required();
  cmd->add_option("--vertex", args->vertex, "Vertex shader (default: the master quad.vert)");
  cmd->add_option("--size", args->size, "Image size WxH")->capture_default_str();
  auto* view = cmd->add_option("--view", args->view, "A named view of the scene");
  cmd->add_option("--camera", args->camera, "Camera PX,PY,PZ:TX,TY,TZ")->excludes(view);
  cmd->add_option("--time", args->time, "Scene time in seconds");
  cmd->add_option("--set", args->sets, "Live setting, e.g. shadows=off, depth=3, color_mode=BRB");
  cmd->add_option("--frames", args->frames, "Extra frames to draw and time");
  cmd->add_option("-o,--output", args->output, "PNG to write")->required();
  runners["render"] = [args] { return run_render(*args); };
}

}  // namespace sb
