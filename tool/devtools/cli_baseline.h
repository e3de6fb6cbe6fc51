// The Khronos command-line baseline: the same baked #version 450 source put through the
// separate tools a build script would call (glslangValidator -G, spirv-opt -O, spirv-cross),
// one process each, so that the benchmark and the report can set shaderbake against what
// projects do without it. Its output is checked under the target's rules (for glsl100es with
// the Appendix A limits) and the result recorded, not enforced: spirv-opt -O followed by
// SPIRV-Cross is known to emit illegal GLSL ES 1.00.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "pipeline/target.h"

namespace sb {

// One finished child process.
struct ProcessRun {
  std::vector<std::string> argv;
  int exit_code = -1;   // -1: could not be started or was killed by a signal
  double wall_ms = 0;   // from spawn to reaped
  double cpu_ms = 0;    // the child's user + system time
  long max_rss_kb = 0;  // the child's peak resident set (getrusage ru_maxrss)
  std::string output;   // stdout and stderr together
};

// Runs argv[0] (looked up on PATH) with stdout and stderr captured in log_file, which is
// removed afterwards. Never throws; a process that cannot be started has exit_code -1.
ProcessRun run_process(const std::vector<std::string>& argv, const std::filesystem::path& log_file);

struct CliBaselineRequest {
  std::string vertex;  // baked #version 450 sources
  std::string fragment;
  Target target = Target::Glsl330;
  // Scratch directory for the intermediate .spv files; created, and removed again when done.
  std::filesystem::path work_dir;
};

struct CliBaselineResult {
  std::string vertex;  // spirv-cross's output, as it came
  std::string fragment;
  std::vector<ProcessRun> processes;       // in the order they ran
  std::map<std::string, double> stage_ms;  // per tool, both shader stages together
  double total_ms = 0;                     // sum of the processes' wall times
  bool valid = false;                      // passes glslang under the target's rules
  std::string validation_error;            // why not, when !valid
};

// The tool names as they are looked up on PATH.
std::vector<std::string> cli_tool_names();

// Fails (nullopt, with the failing command and its output as the error) only when a tool
// cannot be run or exits non-zero; an output that breaks the target's rules is a result.
std::optional<CliBaselineResult> run_cli_baseline(const CliBaselineRequest& request,
                                                  Diagnostics& diags);

}  // namespace sb
