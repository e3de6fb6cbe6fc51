// `shaderbake report`: the sweep of tool/devtools/report.h into DIR (index.html, report.md,
// results.json).
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/command_context.h"
#include "cli/commands.h"
#include "devtools/report.h"
#include "gpu/gpustats.h"

namespace sb {
namespace {

struct ReportArgs {
  std::vector<std::string> variants;
  std::string matrix;
  std::string output;
  std::string sweep = "quick";
  std::string size;
  int frames = 10;
  int first_frame_reps = 5;
  std::vector<std::string> gpu_families;
  bool quiet = false;
  std::vector<std::string> field;
  bool field_only = false;
};

int run_report_command(const ReportArgs& a) {
  CommandContext ctx;
  ReportOptions o;
  o.output_dir = a.output;
  o.variants = a.variants;
  o.matrix_file = a.matrix;
  o.frames = a.frames;
  o.first_frame_reps = a.first_frame_reps;
  o.progress = !a.quiet;
  for (const auto& f : a.field) o.field.emplace_back(f);
  o.field_only = a.field_only;
  if (a.field_only && a.field.empty()) return ctx.fail("--field-only needs --field DIR...");
  for (const auto& f : a.gpu_families) {
    if (f == "none") continue;
    if (!find_gpu_family(f)) {
      return ctx.fail("unknown --gpu-families '" + f + "' (known: " + family_names() + ", none)");
    }
    o.gpu_families.push_back(f);
  }
  if (a.sweep == "quick") {
    o.sweep = SweepSize::Quick;
  } else if (a.sweep == "full") {
    o.sweep = SweepSize::Full;
  } else {
    return ctx.fail("unknown --sweep \"" + a.sweep + "\" (expected quick or full)");
  }
  if (!a.size.empty()) {
    std::istringstream in(a.size);
    char x = 0;
    if (!(in >> o.width >> x >> o.height) || x != 'x' || !in.eof() || o.width < 8 || o.height < 8 ||
        o.width > 4096 || o.height > 4096) {
      return ctx.fail("--size must be WxH between 8x8 and 4096x4096, e.g. 320x240");
    }
  }
  if (a.frames < 10 || a.first_frame_reps < 5) {
    return ctx.fail("--frames must be at least 10 and --first-frame-reps at least 5");
  }
  auto summary = run_report(o, ctx.diags);
  if (!summary) return ctx.report();
  if (a.field_only) {
    std::cout << "report: field records -> " << a.output << "/index.html, report.md\n";
    return ctx.report();
  }
  std::cout << "report: " << summary->programs << " programs, " << summary->configurations
            << " configurations (" << summary->failed << " programs failed) in " << summary->wall_s
            << " s -> " << a.output << "/index.html, report.md, results.json\n";
  return ctx.report();
}

}  // namespace

void register_report_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<ReportArgs>();
  args->matrix = (std::filesystem::path(SHADERBAKE_SOURCE_DIR) / "variants/variants.json").string();
  auto* cmd = app.add_subcommand(
      "report",
      "Measure a sweep of variants under OSMesa and write index.html, report.md, results.json");
  cmd->add_option("variants", args->variants, "Scene or variant names (default: all)");
  cmd->add_option("--matrix", args->matrix, "Variant definitions")->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Output directory")->required();
  cmd->add_option("--sweep", args->sweep, "quick or full")->capture_default_str();
  cmd->add_option("--size", args->size, "Render size WxH (default: quick 128x96, full 320x240)");
  cmd->add_option("--frames", args->frames, "Timed frames per configuration (>= 10)")
      ->capture_default_str();
  cmd->add_option("--first-frame-reps", args->first_frame_reps,
                  "Fresh compiles per program for time to first frame (>= 5)")
      ->capture_default_str();
  for (const auto& f : gpu_families()) args->gpu_families.push_back(f.name);
  cmd->add_option("--gpu-families", args->gpu_families,
                  "AMD families for ACO's statistics (tool/gpu), or none")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "No progress lines");
  cmd->add_option("--field", args->field,
                  "Field records (selftest, the web page, serve --collect): directories of "
                  "*.json or files, merged into per-renderer tables")
      ->check(CLI::ExistingPath);
  cmd->add_flag("--field-only", args->field_only, "Only the --field records: no sweep");
  runners["report"] = [args] { return run_report_command(*args); };
}

}  // namespace sb
