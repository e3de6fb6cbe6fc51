#include "devtools/cli_baseline.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

#include "core/fsutil.h"
#include "pipeline/validate.h"

extern char** environ;

namespace sb {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string command_line(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) out += (out.empty() ? "" : " ") + a;
  return out;
}

// spirv-cross's arguments for a target: the GLSL version and, for the ES dialects, --es.
std::vector<std::string> cross_version_args(Target target) {
  const TargetInfo& info = target_info(target);
  std::vector<std::string> args = {"--version", std::to_string(info.version)};
  if (info.es) args.push_back("--es");
  return args;
}

}  // namespace

ProcessRun run_process(const std::vector<std::string>& argv, const fs::path& log_file) {
  ProcessRun run;
  run.argv = argv;
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  auto start = Clock::now();
  int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    run.output = "cannot run " + argv[0] + ": " + std::strerror(rc);
    return run;
  }
  int status = 0;
  struct rusage usage {};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  run.wall_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  run.max_rss_kb = usage.ru_maxrss;
  run.cpu_ms = (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1000.0 +
               (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1000.0;
  if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  std::string error;
  run.output = read_file(log_file, &error).value_or("");
  std::error_code ec;
  fs::remove(log_file, ec);
  // posix_spawnp reports a missing program through the child's exit status 127.
  if (run.exit_code == 127 && run.output.empty()) run.output = "cannot run " + argv[0];
  return run;
}

std::vector<std::string> cli_tool_names() {
  return {"glslangValidator", "spirv-opt", "spirv-cross"};
}

std::optional<CliBaselineResult> run_cli_baseline(const CliBaselineRequest& request,
                                                  Diagnostics& diags) {
  std::error_code ec;
  fs::create_directories(request.work_dir, ec);
  if (ec) {
    diags.error(SourceLoc{request.work_dir.string()}, "cannot create: " + ec.message());
    return std::nullopt;
  }
  CliBaselineResult result;
  auto cleanup = [&] { fs::remove_all(request.work_dir, ec); };
  const fs::path dir = request.work_dir;
  const fs::path log = dir / "tool.log";
  struct StageFiles {
    const char* stage;  // glslangValidator's -S
    const std::string* source;
    std::string* output;
  };
  const StageFiles stages[] = {{"vert", &request.vertex, &result.vertex},
                               {"frag", &request.fragment, &result.fragment}};
  for (const auto& s : stages) {
    const std::string base = (dir / s.stage).string();
    std::string error;
    if (!write_file_atomic(base + ".glsl", *s.source, &error)) {
      diags.error(SourceLoc{base + ".glsl"}, error);
      cleanup();
      return std::nullopt;
    }
    // -G: OpenGL SPIR-V semantics (loose uniforms), as the in-process pipeline uses; the
    // baked source has no layout locations, so they are assigned automatically. Bindings are
    // not (--auto-map-bindings would put layout(binding) on plain uniforms, which GL rejects);
    // the runtime sets sampler units by name anyway.
    std::vector<std::vector<std::string>> commands = {
        {"glslangValidator", "-G", "--auto-map-locations", "-S", s.stage, "-o", base + ".spv",
         base + ".glsl"},
        {"spirv-opt", "-O", base + ".spv", "-o", base + ".opt.spv"},
        {"spirv-cross", base + ".opt.spv", "--output", base + ".out.glsl"}};
    for (const auto& a : cross_version_args(request.target)) commands[2].push_back(a);
    for (const auto& argv : commands) {
      ProcessRun run = run_process(argv, log);
      result.stage_ms[argv[0]] += run.wall_ms;
      result.total_ms += run.wall_ms;
      bool ok = run.exit_code == 0;
      std::string cmd = command_line(argv), out = run.output;
      result.processes.push_back(std::move(run));
      if (!ok) {
        diags.error({}, "the Khronos CLI baseline failed: " + cmd + "\n" + out);
        cleanup();
        return std::nullopt;
      }
    }
    auto text = read_file(base + ".out.glsl", &error);
    if (!text) {
      diags.error(SourceLoc{base + ".out.glsl"}, error);
      cleanup();
      return std::nullopt;
    }
    *s.output = std::move(*text);
  }
  cleanup();
  Diagnostics check;
  result.valid = validate_with_glslang(result.vertex, result.fragment, request.target, check);
  if (!result.valid) result.validation_error = format_diagnostics(check);
  return result;
}

}  // namespace sb
