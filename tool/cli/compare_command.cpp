// `shaderbake compare A.png B.png`: RMSE, PSNR, maximum difference and the share of pixels
// over a threshold; optionally writes a diff image.
#include <iostream>
#include <memory>

#include "cli/command_context.h"
#include "cli/commands.h"
#include "core/fsutil.h"
#include "core/image.h"

namespace sb {
namespace {

struct CompareArgs {
  std::string a, b, diff;
  int threshold = 1;
  double max_share = -1;  // fail when the share over threshold exceeds this (0..1)
  double min_psnr = -1;
};

int run_compare(const CompareArgs& args) {
  CommandContext ctx;
  std::string error;
  if (!args.diff.empty() && !check_outputs_apart({args.a, args.b}, {args.diff}, &error)) {
    return ctx.fail(error);
  }
  auto a = read_png(args.a, &error);
  auto b = a ? read_png(args.b, &error) : std::nullopt;
  if (!a || !b) return ctx.fail(error);
  auto d = compare_images(*a, *b, args.threshold, &error);
  if (!d) return ctx.fail(error);
  std::cout << format_diff(*d) << "\n";
  if (!args.diff.empty() && !write_png_atomic(args.diff, diff_image(*a, *b), &error)) {
    return ctx.fail(error);
  }
  bool ok = (args.max_share < 0 || d->share_over <= args.max_share) &&
            (args.min_psnr < 0 || d->psnr >= args.min_psnr);
  return ok ? 0 : 3;
}

}  // namespace

void register_compare_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare", "Compare two PNG images");
  cmd->add_option("a", args->a, "First image")->required();
  cmd->add_option("b", args->b, "Second image")->required();
  cmd->add_option("--threshold", args->threshold, "Per-channel threshold in 1/255")
      ->capture_default_str();
  cmd->add_option("--diff", args->diff, "Write an amplified difference image");
  cmd->add_option("--max-share", args->max_share, "Exit 3 when more pixels than this share differ");
  cmd->add_option("--min-psnr", args->min_psnr, "Exit 3 below this PSNR (dB)");
  runners["compare"] = [args] { return run_compare(*args); };
}

}  // namespace sb
