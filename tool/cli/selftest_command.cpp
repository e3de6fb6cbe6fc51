// `shaderbake selftest DIR`: every variant this host can run, timed and compared with the
// build's reference images, as one field record (schema/field-record.schema.json).
#include <iostream>
#include <memory>

#include "cli/cli_args.h"
#include "cli/command_context.h"
#include "cli/commands.h"
#include "core/fsutil.h"
#include "devtools/selftest.h"

namespace sb {
namespace {

struct SelftestArgs {
  std::string dir;
  std::string host = "osmesa";
  std::string api;
  int frames = 5;
  std::string output;
};

// One line per variant on stderr, so that the record alone goes to stdout.
void print_summary(const nlohmann::json& record) {
  std::cerr << "selftest on " << record["host"]["renderer"].get<std::string>() << " ("
            << record["host"]["version"].get<std::string>() << ")\n";
  for (const auto& v : record["variants"]) {
    std::cerr << "  " << v["name"].get<std::string>() << ": " << v["status"].get<std::string>();
    if (v.contains("why")) std::cerr << " (" << v["why"].get<std::string>() << ")";
    if (v.contains("failure")) std::cerr << " at " << v["failure"]["stage"].get<std::string>();
    std::cerr << "\n";
  }
}

int run_selftest_command(const SelftestArgs& a) {
  CommandContext ctx;
  if (a.host != "osmesa" && a.host != "egl") {
    return ctx.fail("--host must be osmesa or egl, not \"" + a.host + "\"");
  }
  if (!a.api.empty() && a.api != "gl" && a.api != "gles") {
    return ctx.fail("--api must be gl or gles, not \"" + a.api + "\"");
  }
  const bool egl = a.api.empty() ? a.host == "egl" : a.api == "gles";
  SelftestOptions o;
  o.dir = a.dir;
  o.host = egl ? sbrt::egl_kind_from_environment() : sbrt::HostKind::Osmesa;
  o.frames = a.frames;
  std::vector<std::string> manifest_errors;
  auto record = run_selftest(o, ctx.diags, &manifest_errors);
  for (const auto& e : manifest_errors) std::cerr << e << "\n";
  if (!record) return manifest_errors.empty() ? ctx.fail("") : 1;
  print_summary(*record);
  const std::string text = record->dump(2) + "\n";
  if (a.output.empty()) {
    std::cout << text;
    return ctx.report();
  }
  std::string error;
  if (!write_file_atomic(a.output, text, &error)) return ctx.fail(error);
  return ctx.report();
}

}  // namespace

void register_selftest_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<SelftestArgs>();
  auto* cmd = app.add_subcommand(
      "selftest", "Run every variant this host can, time it and check its pixels: a field record");
  cmd->add_option("dir", args->dir, "Variant directory (built with --references for the errors)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--host", args->host, "osmesa (desktop GL) or egl (GLES)")->capture_default_str();
  cmd->add_option("--api", args->api, "gl (OSMesa) or gles (EGL)");
  cmd->add_option("--frames", args->frames, "Timed frames per view (the median is recorded)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Write the record here (default: stdout)")
      ->check(output_file());
  runners["selftest"] = [args] { return run_selftest_command(*args); };
}

}  // namespace sb
