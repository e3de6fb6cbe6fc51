// The CLI's subcommands. Each parses into an options struct and calls the core library.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <string>

namespace sb {

using CommandRunners = std::map<std::string, std::function<int()>>;

void register_commands(CLI::App& app);
int run_selected_command(CLI::App& app);

// One file per command in this folder.
void register_bake_command(CLI::App& app, CommandRunners& runners);
void register_render_command(CLI::App& app, CommandRunners& runners);
void register_compile_command(CLI::App& app, CommandRunners& runners);
void register_build_command(CLI::App& app, CommandRunners& runners);
void register_compare_command(CLI::App& app, CommandRunners& runners);
void register_serve_command(CLI::App& app, CommandRunners& runners);
void register_reference_command(CLI::App& app, CommandRunners& runners);
void register_report_command(CLI::App& app, CommandRunners& runners);
void register_manifest_command(CLI::App& app, CommandRunners& runners);
void register_gpustats_command(CLI::App& app, CommandRunners& runners);
void register_selftest_command(CLI::App& app, CommandRunners& runners);

}  // namespace sb
