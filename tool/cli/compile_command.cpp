// `shaderbake compile`: one scene, one target, through the whole pipeline.
#include <iostream>
#include <memory>

#include "build/build.h"
#include "cli/cache_args.h"
#include "cli/cli_args.h"
#include "cli/command_context.h"
#include "cli/commands.h"
#include "core/fsutil.h"
#include "pipeline/pipeline.h"

namespace sb {
namespace {

struct CompileArgs {
  std::string scene;
  std::string target;
  std::string opt{opt_level_name(kDefaultOptLevel)};
  std::string precision = "highp";
  std::string output;
  std::string dump;
  std::string depfile;
  std::string depfile_target;
  CacheArgs cache;
  std::string manifest;
  std::string shader_dir;
  bool no_driver = false;
  bool minify = false;
};

int run_compile(const CompileArgs& a) {
  CommandContext ctx;
  auto target = target_from_name(a.target);
  if (!target) {
    return ctx.fail("unknown target \"" + a.target + "\" (expected " + target_names_text() + ")");
  }
  auto opt = opt_level_from_name(a.opt);
  if (!opt) {
    return ctx.fail("unknown --opt \"" + a.opt + "\" (expected " + opt_level_names_text() + ")");
  }
  if (a.precision != "highp" && a.precision != "mediump") {
    return ctx.fail("unknown --precision \"" + a.precision + "\" (expected highp or mediump)");
  }
  VariantRequest request{a.scene, *target, *opt, a.precision == "mediump", a.minify};
  BuildOptions options;
  options.output_dir = a.output;
  options.dump_dir = a.dump;
  options.depfile = a.depfile;
  options.depfile_target = a.depfile_target;
  std::string error;
  auto remote = open_remote_cache(a.cache, &error);
  if (!error.empty()) return ctx.fail(error);
  options.cache_dir = a.cache.dir;
  options.remote_cache = remote.get();
  options.manifest_path = a.manifest;
  options.shader_dir = a.shader_dir;
  options.validation.driver = !a.no_driver;
  options.jobs = 1;
  auto built = build_variants({request}, options, ctx.diags);
  if (!built) return ctx.report();
  for (const auto& v : built->variants) {
    std::cout << "compiled " << v.name << ": " << v.fragment_file << " (" << v.fragment_bytes
              << " bytes), " << v.vertex_file
              << (v.from_remote  ? " (cached, remote)"
                  : v.from_cache ? " (cached)"
                                 : "")
              << "\n";
  }
  return ctx.report();
}

}  // namespace

void register_compile_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<CompileArgs>();
  auto* cmd = app.add_subcommand("compile", "Compile one scene for one target into DIR");
  cmd->add_option("--scene", args->scene, "Scene file")->required();
  cmd->add_option("--target", args->target, target_names_text())->required();
  cmd->add_option("--opt", args->opt, opt_level_names_text())->capture_default_str();
  cmd->add_option("--precision", args->precision,
                  "ES fragment precision: highp (where the host has it) or mediump")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Output directory")->required();
  cmd->add_option("--dump", args->dump, "Write every stage's intermediate into this directory");
  cmd->add_option("--depfile,--MF", args->depfile, "Write a Make-style depfile");
  cmd->add_option("--MT", args->depfile_target,
                  "The depfile's target, as the build tool names the output (default: the "
                  "manifest's path)");
  add_cache_options(cmd, &args->cache);
  cmd->add_option("--manifest", args->manifest,
                  "Write the manifest here instead of DIR/manifest.json (paths stay relative "
                  "to DIR; merge several with `shaderbake manifest`)");
  cmd->add_option("--shader-dir", args->shader_dir,
                  "The master shader's directory (default: the installed one)");
  cmd->add_flag("--no-driver-check", args->no_driver, "Skip compiling with Mesa (glslang only)");
  cmd->add_flag("--minify", args->minify, kMinifyHelp);
  runners["compile"] = [args] { return run_compile(*args); };
}

}  // namespace sb
