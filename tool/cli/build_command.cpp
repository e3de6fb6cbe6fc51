// `shaderbake build`: the variant matrix of variants/ (or the named variants) into DIR.
#include <iostream>
#include <memory>

#include "build/build.h"
#include "cli/cache_args.h"
#include "cli/cli_args.h"
#include "cli/command_context.h"
#include "cli/commands.h"
#include "devtools/references.h"

namespace sb {
namespace {

struct BuildArgs {
  std::vector<std::string> variants;  // "lite-glsl330" names; empty: all
  std::string matrix;
  std::string output;
  std::string dump;
  std::string depfile;
  CacheArgs cache;
  int jobs = 0;
  bool no_driver = false;
  bool timings = false;
  bool minify = false;
  bool references = false;
};

int run_build(const BuildArgs& a) {
  CommandContext ctx;
  std::vector<SourceLoc> origins, selected_origins;
  auto matrix = load_variant_matrix(a.matrix, ctx.diags, &origins);
  if (!matrix) return ctx.report();
  std::vector<VariantRequest> selected;
  for (std::size_t i = 0; i < matrix->size(); ++i) {
    const VariantRequest& r = (*matrix)[i];
    std::string stem = std::filesystem::path(r.scene_file).stem().string();
    std::string name = variant_name(stem, r.target);
    bool wanted = a.variants.empty();
    for (const auto& v : a.variants) wanted = wanted || v == name || v == stem;
    if (wanted) selected.push_back(r);
    if (wanted) selected_origins.push_back(origins[i]);
    if (wanted && a.minify) selected.back().minify = true;
  }
  if (selected.empty()) {
    return ctx.fail("no variant matches the names given");
  }
  BuildOptions options;
  options.output_dir = a.output;
  options.dump_dir = a.dump;
  options.depfile = a.depfile;
  std::string error;
  auto remote = open_remote_cache(a.cache, &error);
  if (!error.empty()) return ctx.fail(error);
  options.cache_dir = a.cache.dir;
  options.remote_cache = remote.get();
  options.jobs = a.jobs;
  options.inputs = {a.matrix};
  options.origins = selected_origins;
  options.validation.driver = !a.no_driver;
  auto built = build_variants(selected, options, ctx.diags);
  if (!built) return ctx.report();
  const std::filesystem::path manifest = std::filesystem::path(a.output) / "manifest.json";
  if (a.references && !add_reference_images(selected, a.output, manifest, ctx.diags)) {
    return ctx.report();
  }
  for (const auto& v : built->variants) {
    std::cout << "built " << v.name << " (" << v.fragment_bytes << " bytes"
              << (v.from_remote  ? ", cached, remote)"
                  : v.from_cache ? ", cached)"
                                 : ")");
    if (a.timings) {
      for (const auto& [stage, ms] : v.stage_ms) std::cout << " " << stage << "=" << ms << "ms";
    }
    std::cout << "\n";
  }
  if (!options.cache_dir.empty() || remote)
    std::cout << cache_stats_line(*built, remote.get()) << "\n";
  std::cout << built->variants.size() << " variants in " << built->wall_ms << " ms -> " << a.output
            << "/manifest.json\n";
  return ctx.report();
}

}  // namespace

void register_build_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<BuildArgs>();
  args->matrix = (std::filesystem::path(SHADERBAKE_SOURCE_DIR) / "variants/variants.json").string();
  auto* cmd = app.add_subcommand("build", "Build the variant matrix into DIR with a manifest");
  cmd->add_option("variants", args->variants, "Variant or scene names (default: all)");
  cmd->add_option("--matrix", args->matrix, "Variant definitions")->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Output directory")->required();
  cmd->add_option("-j,--jobs", args->jobs, "Parallel jobs (default: one per core)");
  cmd->add_option("--dump", args->dump, "Write every stage's intermediate into this directory");
  cmd->add_option("--depfile,--MF", args->depfile, "Write a Make-style depfile");
  add_cache_options(cmd, &args->cache);
  cmd->add_flag("--no-driver-check", args->no_driver, "Skip compiling with Mesa (glslang only)");
  cmd->add_flag("--timings", args->timings, "Print each variant's time per stage");
  cmd->add_flag("--minify", args->minify, kMinifyHelp);
  cmd->add_flag("--references", args->references,
                "Also write each scene's raw master, drawn on OSMesa at 64x48 per view, as "
                "references/SCENE-VIEW.png (what `selftest` compares a host's pixels with)");
  runners["build"] = [args] { return run_build(*args); };
}

}  // namespace sb
