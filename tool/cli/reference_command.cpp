// `shaderbake reference`: renders a scene with the float64 CPU reference tracer.
#include <iostream>
#include <memory>

#include "cli/cli_args.h"
#include "cli/command_context.h"
#include "cli/commands.h"
#include "core/fsutil.h"
#include "reference/reference.h"
#include "render/render.h"

namespace sb {
namespace {

struct ReferenceArgs {
  std::string scene;
  FrameArgs frame;
  std::string output;
  std::string raw;
  int threads = 2;
};

int run_reference(const ReferenceArgs& a) {
  CommandContext ctx;
  auto scene = load_scene(a.scene, ctx.diags);
  if (!scene) return ctx.fail("");
  ReferenceRequest request;
  request.scene = &*scene;
  request.threads = a.threads;
  std::string error;
  if (!resolve_size_and_view(*scene, a.frame, &request.width, &request.height, &request.view,
                             &error)) {
    return ctx.fail(error);
  }
  if (a.threads < 1 || a.threads > 64) return ctx.fail("--threads must be in 1..64");
  if (!a.raw.empty()) {
    std::string ext = std::filesystem::path(a.raw).extension().string();
    if (ext != ".pfm" && ext != ".f32") return ctx.fail("--raw must end in .pfm or .f32");
  }
  request.time = a.frame.time;
  std::vector<std::filesystem::path> outputs{a.output};
  if (!a.raw.empty()) outputs.emplace_back(a.raw);
  if (!check_outputs_apart({a.scene}, outputs, &error)) return ctx.fail(error);
  if (!resolve_settings(a.frame, &request.settings, &error)) return ctx.fail(error);
  auto result = render_reference(request, ctx.diags);
  if (!result) return ctx.fail("");
  if (!a.raw.empty() &&
      !write_float_image_atomic(a.raw, request.width, request.height, result->linear_rgb, &error)) {
    return ctx.fail(error);
  }
  if (!write_png_atomic(a.output, result->image, &error)) return ctx.fail(error);
  std::cout << "reference " << a.output << " (" << request.width << "x" << request.height
            << ", float64, " << request.threads << " threads): " << result->ms << " ms\n";
  ctx.report();
  return 0;
}

}  // namespace

void register_reference_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<ReferenceArgs>();
  auto* cmd =
      app.add_subcommand("reference", "Render a scene with the float64 CPU reference tracer");
  cmd->add_option("--scene", args->scene, "Scene file (JSON)")->required();
  add_frame_options(cmd, &args->frame);
  cmd->add_option("--threads", args->threads, "Worker threads")->capture_default_str();
  cmd->add_option("-o,--output", args->output, "PNG to write")->required()->check(output_file());
  cmd->add_option("--raw", args->raw,
                  "Also write the float output: OUT.pfm (PFM) or OUT.f32 (raw, top row first)")
      ->check(output_file());
  runners["reference"] = [args] { return run_reference(*args); };
}

}  // namespace sb
