// `shaderbake reference`: renders a scene with the float64 CPU reference tracer.
#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "reference/reference.h"
#include "render/render.h"

namespace sb {
namespace {

struct ReferenceArgs {
  std::string scene;
  std::string size = "800x600";
  std::string view;
  std::string camera;
  double time = 0.0;
  std::vector<std::string> sets;
  std::string output;
  std::string raw;
  int threads = 2;
};

int run_reference(const ReferenceArgs& a) {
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
  ReferenceRequest request;
  request.scene = &*scene;
  request.threads = a.threads;
  if (!parse_size(a.size, &request.width, &request.height)) {
    return fail(kSizeError);
  }
  std::string view_error;
  auto view = choose_view(*scene, a.view, a.camera, &view_error);
  if (!view) return fail(view_error);
  request.view = *view;
  if (a.threads < 1 || a.threads > 64) return fail("--threads must be in 1..64");
  if (!a.raw.empty()) {
    std::string ext = std::filesystem::path(a.raw).extension().string();
    if (ext != ".pfm" && ext != ".f32") return fail("--raw must end in .pfm or .f32");
  }
  request.time = a.time;
  for (const auto& s : a.sets) {
    std::string name, error;
    int value = 0;
    if (!parse_setting_override(s, &name, &value, &error)) return fail(error);
    request.settings[name] = value;
  }
  auto result = render_reference(request, diags);
  if (!result) {
    std::cerr << format_diagnostics(diags);
    return 1;
  }
  std::string error;
  if (!a.raw.empty() &&
      !write_float_image_atomic(a.raw, request.width, request.height, result->linear_rgb, &error)) {
    return fail(error);
  }
  if (!write_png_atomic(a.output, result->image, &error)) return fail(error);
  std::cout << "reference " << a.output << " (" << request.width << "x" << request.height
            << ", float64, " << request.threads << " threads): " << result->ms << " ms\n";
  std::cerr << format_diagnostics(diags);
  return 0;
}

}  // namespace

void register_reference_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<ReferenceArgs>();
  auto* cmd =
      app.add_subcommand("reference", "Render a scene with the float64 CPU reference tracer");
  cmd->add_option("--scene", args->scene, "Scene file (JSON)")->required();
  cmd->add_option("--size", args->size, "Image size WxH")->capture_default_str();
  auto* view = cmd->add_option("--view", args->view, "A named view of the scene");
  cmd->add_option("--camera", args->camera, "Camera PX,PY,PZ:TX,TY,TZ")->excludes(view);
  cmd->add_option("--time", args->time, "Scene time in seconds")->check(finite_number());
  cmd->add_option("--set", args->sets, "Live setting, e.g. shadows=off, depth=3, color_mode=BRB");
  cmd->add_option("--threads", args->threads, "Worker threads")->capture_default_str();
  cmd->add_option("-o,--output", args->output, "PNG to write")->required()->check(output_file());
  cmd->add_option("--raw", args->raw,
                  "Also write the float output: OUT.pfm (PFM) or OUT.f32 (raw, top row first)")
      ->check(output_file());
  runners["reference"] = [args] { return run_reference(*args); };
}

}  // namespace sb
