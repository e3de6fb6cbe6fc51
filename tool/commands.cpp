#include "commands.h"

#include <functional>
#include <iostream>
#include <map>
#include <memory>

#include "bake.h"
#include "fsutil.h"
#include "scene.h"
#include "source_map.h"

namespace sb {
namespace {

int report(const Diagnostics& diags) {
  std::cerr << format_diagnostics(diags);
  return diags.has_errors() ? 1 : 0;
}

struct BakeArgs {
  std::string scene;
  std::string output;
  std::string shader_dir;
};

int run_bake(const BakeArgs& a) {
  Diagnostics diags;
  auto scene = load_scene(a.scene, diags);
  if (!scene) return report(diags);
  BakeOptions options{a.shader_dir.empty() ? default_shader_dir() : std::filesystem::path(a.shader_dir)};
  auto baked = bake_scene(*scene, options, diags);
  if (!baked) return report(diags);
  std::string error;
  // The source map first: a baked shader without its map could not report errors properly.
  if (!write_file_atomic(a.output + ".map.json", source_map_json(baked->fragment), &error) ||
      !write_file_atomic(a.output, baked->fragment.str(), &error)) {
    diags.error(SourceLoc{a.output}, error);
    return report(diags);
  }
  return report(diags);
}

CommandRunners& runners() {
  static CommandRunners r;
  return r;
}

void add_bake(CLI::App& app) {
  auto args = std::make_shared<BakeArgs>();
  auto* cmd = app.add_subcommand("bake", "Specialise the master shader for a scene (#version 450)");
  cmd->add_option("--scene", args->scene, "Scene file (JSON)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "Baked fragment shader to write")->required();
  cmd->add_option("--shader-dir", args->shader_dir, "Master shader directory");
  runners()["bake"] = [args] { return run_bake(*args); };
}

}  // namespace

void register_commands(CLI::App& app) {
  add_bake(app);
  register_render_command(app, runners());
  register_compile_command(app, runners());
  register_build_command(app, runners());
  register_compare_command(app, runners());
  register_serve_command(app, runners());
  register_reference_command(app, runners());
  register_report_command(app, runners());
  register_manifest_command(app, runners());
}

int run_selected_command(CLI::App& app) {
  for (auto* sub : app.get_subcommands()) {
    auto it = runners().find(sub->get_name());
    if (it != runners().end()) return it->second();
  }
  return 2;
}

}  // namespace sb
