// `shaderbake gpustats [DIR|FILE.frag]... [--scene S]... [--family F,...] [--json OUT]`: AMD's
// compiler statistics per family (tool/gpu/gpustats.h) for variant pairs (a directory: every
// NAME.frag beside its NAME.vert) and, per --scene, the raw baked master as the baseline.
#include <algorithm>
#include <iostream>
#include <memory>

#include "cli/cli_args.h"
#include "cli/command_context.h"
#include "cli/commands.h"
#include "core/fsutil.h"
#include "gpu/gpustats.h"
#include "pipeline/bake.h"
#include "scene/scene.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

struct GpuStatsArgs {
  std::vector<std::string> inputs;
  std::vector<std::string> scenes;
  std::vector<std::string> families;
  std::string json;
  int repeats = 3;
};

bool add_pair(const fs::path& frag, std::vector<GpuProgram>* out, Diagnostics& diags) {
  fs::path vert = fs::path(frag).replace_extension(".vert");
  std::string error;
  auto f = read_file(frag, &error);
  auto v = f ? read_file(vert, &error) : std::nullopt;
  if (!f || !v) {
    diags.error({frag.string()}, error + " (a fragment shader needs its .vert beside it)");
    return false;
  }
  out->push_back({frag.stem().string(), *v, *f});
  return true;
}

bool collect_inputs(const GpuStatsArgs& a, std::vector<GpuProgram>* out, Diagnostics& diags) {
  for (const auto& input : a.inputs) {
    std::error_code ec;
    if (!fs::is_directory(input, ec)) {
      if (!add_pair(input, out, diags)) return false;
      continue;
    }
    std::vector<fs::path> frags;
    fs::directory_iterator it(input, ec);
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
      std::error_code file_ec;
      if (it->is_regular_file(file_ec) && it->path().extension() == ".frag") {
        frags.push_back(it->path());
      }
    }
    if (ec) {
      diags.error({input}, "cannot read this directory: " + ec.message());
      return false;
    }
    std::sort(frags.begin(), frags.end());
    if (frags.empty()) diags.error({input}, "no .frag files in this directory");
    for (const auto& f : frags) {
      if (!add_pair(f, out, diags)) return false;
    }
  }
  for (const auto& scene_file : a.scenes) {
    auto scene = load_scene(scene_file, diags);
    if (!scene) return false;
    // Baked as compile bakes it, NaN guard included (every variant has it: baked.h), so that the
    // baseline differs from a variant only by what the pipeline does after the bake.
    BakeOptions options{default_shader_dir()};
    options.discard_nan = true;
    auto baked = bake_scene(*scene, options, diags);
    if (!baked) return false;
    out->push_back({fs::path(scene_file).stem().string() + "/raw", baked->vertex.str(),
                    baked->fragment.str()});
  }
  return !diags.has_errors();
}

int run_gpustats(const GpuStatsArgs& a) {
  CommandContext ctx;
  if (a.inputs.empty() && a.scenes.empty()) {
    return ctx.fail("nothing to measure: give variant directories, .frag files or --scene");
  }
  std::string error;
  if (!a.json.empty() && !check_output_file(a.json, &error)) return ctx.fail(error);
  for (const auto& f : a.families) {
    if (!find_gpu_family(f))
      return ctx.fail("unknown --family '" + f + "' (known: " + family_names() + ")");
  }
  std::vector<std::string> families = a.families;
  if (families.empty()) {
    for (const auto& f : gpu_families()) families.push_back(f.name);
  }
  std::vector<GpuProgram> programs;
  if (!collect_inputs(a, &programs, ctx.diags)) return ctx.report();
  auto results = measure_gpu_stats(programs, families, a.repeats);
  std::cout << gpu_stats_table(results);
  if (!a.json.empty() && !write_file_atomic(a.json, gpu_stats_json(results), &error)) {
    return ctx.fail(error);
  }
  // A family that could not be measured anywhere (no loader, no RADV) is an error.
  for (const auto& r : results) {
    if (!r.error.empty()) ctx.diags.error({}, r.name + ": not measurable: " + r.error);
    for (const auto& f : r.families) {
      if (!f.stats) ctx.diags.error({}, r.name + " on " + f.family + ": " + f.error);
    }
  }
  return ctx.report();
}

}  // namespace

void register_gpustats_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<GpuStatsArgs>();
  auto* cmd = app.add_subcommand(
      "gpustats",
      "AMD compiler (ACO, RADV null device) statistics per GPU family: VGPRs, waves, spills, "
      "instructions, latency and throughput estimates, pipeline creation time");
  cmd->add_option("inputs", args->inputs, "Variant directories or .frag files (beside .vert)")
      ->check(CLI::ExistingPath);
  cmd->add_option("--scene", args->scenes,
                  "Also measure this scene's raw baked master (NaN guard included)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--family", args->families,
                  "RADV families (default: all: " + family_names() + ")")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->add_option("--json", args->json, "Write every statistic as JSON")->check(output_file());
  cmd->add_option("--repeats", args->repeats, "Pipeline creations per program and family")
      ->check(CLI::Range(1, 50))
      ->capture_default_str();
  runners["gpustats"] = [args] { return run_gpustats(*args); };
}

}  // namespace sb
