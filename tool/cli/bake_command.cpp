// `shaderbake bake --scene S -o OUT.frag`: the baked master (#version 450) and its source map.
#include <memory>

#include "cli/cli_args.h"
#include "cli/command_context.h"
#include "cli/commands.h"
#include "core/fsutil.h"
#include "core/source_map.h"
#include "pipeline/bake.h"
#include "scene/scene.h"

namespace sb {
namespace {

struct BakeArgs {
  std::string scene;
  std::string output;
  std::string shader_dir;
};

int run_bake(const BakeArgs& a) {
  CommandContext ctx;
  const std::string map_file = a.output + ".map.json";
  std::string error;
  // Both outputs are checked before either is written, so a refusal leaves nothing behind.
  if (!check_output_file(a.output, &error) || !check_output_file(map_file, &error)) {
    return ctx.fail(error);
  }
  auto scene = load_scene(a.scene, ctx.diags);
  if (!scene) return ctx.report();
  BakeOptions options{a.shader_dir.empty() ? default_shader_dir()
                                           : std::filesystem::path(a.shader_dir)};
  auto baked = bake_scene(*scene, options, ctx.diags);
  if (!baked) return ctx.report();
  std::vector<std::filesystem::path> inputs{a.scene};
  for (const auto& [d, sha] : baked->fragment.dependencies) inputs.emplace_back(d);
  if (!check_outputs_apart(inputs, {a.output, map_file}, &error)) return ctx.fail(error);
  // The source map first: a baked shader without its map could not report errors properly.
  if (!write_file_atomic(map_file, source_map_json(baked->fragment), &error) ||
      !write_file_atomic(a.output, baked->fragment.str(), &error)) {
    ctx.diags.error(SourceLoc{}, error);
    std::error_code ec;
    std::filesystem::remove(map_file, ec);  // the map of a shader that was not written
  }
  return ctx.report();
}

}  // namespace

void register_bake_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<BakeArgs>();
  auto* cmd = app.add_subcommand("bake", "Specialise the master shader for a scene (#version 450)");
  cmd->add_option("--scene", args->scene, "Scene file (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "Baked fragment shader to write")
      ->required()
      ->check(output_file({".map.json"}));
  cmd->add_option("--shader-dir", args->shader_dir, "Master shader directory");
  runners["bake"] = [args] { return run_bake(*args); };
}

}  // namespace sb
