// The shaderbake CLI: a thin layer over the core library that parses arguments, runs a
// stage and prints its diagnostics.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.h"
#include "core/version.h"

int main(int argc, char** argv) {
  CLI::App app{"shaderbake: one master ray-tracer shader, baked and compiled for every GL"};
  app.set_version_flag("--version", std::string("shaderbake ") + sb::kVersion);
  app.require_subcommand(1);
  sb::register_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // As every other error is printed, and exit 2 (a usage error) instead of CLI11's codes.
    std::cerr << "error: " << e.what() << "\nRun with --help for more information.\n";
    return 2;
  }
  return sb::run_selected_command(app);
}
