// One frame of a shader file rendered by the shaderbake CLI in a child process under a chosen
// Gallium driver: Mesa reads GALLIUM_DRIVER once, when it loads, so another driver needs another
// process. The CLI prints GL_RENDERER, and the frame counts only if it names the driver (Mesa
// falls back to llvmpipe silently when a driver is not built in). Used by the equivalence test
// and the generated suite for softpipe against llvmpipe.
#pragma once

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "core/image.h"

namespace sb::test {

struct CliFrame {
  std::filesystem::path cli;  // the shaderbake executable
  std::string driver;         // "softpipe", "llvmpipe"
  std::filesystem::path fragment, vertex, scene;
  int width = 32, height = 24;
  std::string view;  // a named view of the scene; empty for its camera
  double time = 0.0;
};

inline std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Renders f into png; on failure (the child failed, or another driver drew) nullopt and *error.
inline std::optional<Image> render_with_driver(const CliFrame& f, const std::filesystem::path& png,
                                               std::string* error) {
  char time[40];
  std::snprintf(time, sizeof time, "%.17g", f.time);
  std::string cmd =
      "env GALLIUM_DRIVER=" + shell_quoted(f.driver) + " MESA_SHADER_CACHE_DISABLE=true " +
      shell_quoted(f.cli.string()) + " render " + shell_quoted(f.fragment.string()) + " --vertex " +
      shell_quoted(f.vertex.string()) + " --scene " + shell_quoted(f.scene.string()) + " --size " +
      std::to_string(f.width) + "x" + std::to_string(f.height) + " --time " + time;
  if (!f.view.empty()) cmd += " --view " + shell_quoted(f.view);
  cmd += " -o " + shell_quoted(png.string()) + " 2>&1";
  std::string said;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) {
    *error = "cannot run " + cmd;
    return std::nullopt;
  }
  char line[512];
  while (std::fgets(line, sizeof line, pipe)) said += line;
  if (pclose(pipe) != 0) {
    *error = cmd + " failed:\n" + said;
    return std::nullopt;
  }
  if (said.find(", " + f.driver) == std::string::npos) {
    *error = "GALLIUM_DRIVER=" + f.driver + " did not render with " + f.driver + ": " + said;
    return std::nullopt;
  }
  return read_png(png, error);
}

}  // namespace sb::test
