// `shaderbake manifest`: merges per-variant manifests into one manifest.json. The CMake
// function compiles each variant on its own (so an edit rebuilds only its dependants) and ends
// with this step.
#include <iostream>
#include <memory>

#include "build/manifest.h"
#include "cli/cli_args.h"
#include "cli/command_context.h"
#include "cli/commands.h"
#include "core/fsutil.h"

namespace sb {
namespace {

struct ManifestArgs {
  std::vector<std::string> parts;
  std::string output;
};

int run_manifest(const ManifestArgs& a) {
  CommandContext ctx;
  std::vector<std::filesystem::path> parts(a.parts.begin(), a.parts.end());
  std::string error;
  if (!check_outputs_apart(parts, {a.output}, &error)) return ctx.fail(error);
  auto merged = merge_manifests(parts, ctx.diags);
  if (merged && !write_file_atomic(a.output, merged->dump(2) + "\n", &error)) {
    ctx.diags.error(SourceLoc{a.output}, error);
  }
  if (ctx.report() != 0) return 1;
  std::cout << "merged " << (*merged)["variants"].size() << " variants -> " << a.output << "\n";
  return 0;
}

}  // namespace

void register_manifest_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<ManifestArgs>();
  auto* cmd = app.add_subcommand("manifest", "Merge per-variant manifests into one manifest.json");
  cmd->add_option("parts", args->parts, "Manifests to merge (paths relative to one directory)")
      ->required();
  cmd->add_option("-o,--output", args->output, "The merged manifest")
      ->required()
      ->check(output_file());
  runners["manifest"] = [args] { return run_manifest(*args); };
}

}  // namespace sb
