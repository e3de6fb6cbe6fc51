#include "cli/commands.h"

namespace sb {
namespace {

CommandRunners& runners() {
  static CommandRunners r;
  return r;
}

}  // namespace

void register_commands(CLI::App& app) {
  register_bake_command(app, runners());
  register_render_command(app, runners());
  register_compile_command(app, runners());
  register_build_command(app, runners());
  register_compare_command(app, runners());
  register_serve_command(app, runners());
  register_reference_command(app, runners());
  register_report_command(app, runners());
  register_manifest_command(app, runners());
  register_gpustats_command(app, runners());
  register_selftest_command(app, runners());
}

int run_selected_command(CLI::App& app) {
  for (auto* sub : app.get_subcommands()) {
    auto it = runners().find(sub->get_name());
    if (it != runners().end()) return it->second();
  }
  return 2;
}

}  // namespace sb
