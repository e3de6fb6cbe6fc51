// Shared by the runtime_*_test.cpp files: running the CLI and the viewer as subprocesses, and
// one build of the lite variants per tool binary, shared by every test process (ctest runs each
// test in its own process) under a file lock.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "build/manifest.h"
#include "core/image.h"
#include "support/temp_dir.h"

namespace sbrt_test {

namespace fs = std::filesystem;

struct CommandResult {
  int status = -1;  // the exit code, or -1 when the command did not exit normally
  std::string out, err;
};

inline std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_all(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A fresh directory under the system temp dir, removed by the destructor (unit/temp_dir.h).
using TempDir = sb::test::ScopedTempDir;

// Runs `env ... command` through the shell, capturing stdout and stderr.
inline CommandResult run(const std::string& command, const std::string& env = "") {
  static int counter = 0;
  const fs::path base = fs::temp_directory_path() / ("sb-rt-cmd-" + std::to_string(::getpid()) +
                                                     "-" + std::to_string(counter++));
  const std::string out = base.string() + ".out", err = base.string() + ".err";
  const std::string line =
      (env.empty() ? "" : "env " + env + " ") + command + " >" + out + " 2>" + err;
  const int raw = std::system(line.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_all(out);
  r.err = read_all(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

inline std::string cli() {
  return SB_SHADERBAKE_EXE;
}

// What the shared lite build depends on, by content: the tool binary, and every file under
// shaders_src/ and variants/ (the tool reads the master from the source tree, so a shader edit
// leaves the binary as it was). A key on the binary's mtime tested stale variants after one.
inline std::string lite_build_key() {
  std::string all = read_all(SB_SHADERBAKE_EXE);
  std::vector<fs::path> files;
  for (const char* folder : {"shaders_src", "variants"}) {
    for (const auto& e : fs::recursive_directory_iterator(fs::path(SB_SOURCE_DIR) / folder)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) all += f.string() + '\0' + read_all(f) + '\0';
  return sb::sha256_hex(all).substr(0, 16);
}

// The shared lite builds of other keys (an earlier binary, a shader edit) that no test process
// has used for an hour are removed, each under its own lock, so the temp dir keeps about one
// build per tree in use instead of one per edit (the rule ccache's cleanup follows: least
// recently used first). `keep` is this process's own.
inline void prune_stale_lite_builds(const fs::path& keep) {
  std::error_code ec;
  const std::string stem = "sb-rt-lite-" + std::to_string(::getuid()) + "-";
  const auto cutoff = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path(), ec)) {
    const fs::path dir = e.path();
    if (dir.filename().string().rfind(stem, 0) != 0 || dir == keep || !e.is_directory(ec)) continue;
    const auto used = fs::last_write_time(dir, ec);
    if (ec || used > cutoff) continue;
    const std::string lock_path = dir.string() + ".lock";
    const int lock = ::open(lock_path.c_str(), O_CREAT | O_RDWR, 0600);
    if (lock < 0) continue;
    if (::flock(lock, LOCK_EX | LOCK_NB) == 0) {
      fs::remove_all(dir, ec);
      fs::remove(lock_path, ec);
    }
    ::close(lock);
  }
}

// The lite variants (all four targets) with manifest and textures, built once per CLI binary.
// Tests must not modify it: copy_variants() gives a private copy.
inline fs::path lite_variants() {
  static const fs::path dir = [] {
    // For working on the runtime while the master shader is mid-edit: a directory built earlier.
    if (const char* prebuilt = std::getenv("SB_TEST_LITE_VARIANTS")) return fs::path(prebuilt);
    std::error_code ec;
    const fs::path shared = fs::temp_directory_path() /
                            ("sb-rt-lite-" + std::to_string(::getuid()) + "-" + lite_build_key());
    const std::string lock_path = shared.string() + ".lock";
    const int lock = ::open(lock_path.c_str(), O_CREAT | O_RDWR, 0600);
    if (lock >= 0) ::flock(lock, LOCK_EX);
    if (!fs::exists(shared / "manifest.json")) {
      const fs::path staging = shared.string() + ".staging-" + std::to_string(::getpid());
      fs::remove_all(staging, ec);
      CommandResult r = run(cli() + " build lite -o " + staging.string());
      if (r.status == 0) {
        fs::remove_all(shared, ec);
        fs::rename(staging, shared, ec);
      } else {
        ADD_FAILURE() << "shaderbake build lite failed:\n" << r.out << r.err;
      }
    }
    fs::last_write_time(shared, fs::file_time_type::clock::now(), ec);  // used now
    if (lock >= 0) ::close(lock);
    prune_stale_lite_builds(shared);
    return shared;
  }();
  return dir;
}

inline void copy_variants(const fs::path& from, const fs::path& to) {
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

inline nlohmann::json read_json(const fs::path& p) {
  return nlohmann::json::parse(read_all(p));
}
inline void write_json(const fs::path& p, const nlohmann::json& j) {
  std::ofstream(p, std::ios::binary) << j.dump(2) << "\n";
}

// Two PNGs compared (threshold in 1/255 per channel for share_over); nullopt, with a test
// failure added, when either cannot be read or they differ in size.
inline std::optional<sb::ImageDiff> diff_pngs(const fs::path& a, const fs::path& b, int threshold) {
  std::string error;
  auto ia = sb::read_png(a, &error);
  auto ib = ia ? sb::read_png(b, &error) : std::nullopt;
  auto diff = ib ? sb::compare_images(*ia, *ib, threshold, &error) : std::nullopt;
  if (!diff) ADD_FAILURE() << a << " vs " << b << ": " << error;
  return diff;
}

// The same picture: a maximum difference of 0 in every channel of every pixel. Every host here
// runs the same llvmpipe into an FBO, and every variant renders like the master it came from.
inline void expect_identical(const fs::path& a, const fs::path& b) {
  if (auto d = diff_pngs(a, b, 1)) {
    EXPECT_EQ(d->max_diff, 0) << a << " vs " << b << ": " << sb::format_diff(*d);
  }
}

// A window's picture against an offscreen one: at least 99.9% of pixels within 2/255 per
// channel. Mesa draws a window-system framebuffer upside down, which rounds each pixel's
// interpolated ray differently by an ulp (runtime/hosts/render_target.h); on lite's views that
// leaves a few pixels one step off.
inline void expect_equivalent(const fs::path& a, const fs::path& b) {
  if (auto d = diff_pngs(a, b, 2)) {
    EXPECT_LE(d->share_over, 0.001) << a << " vs " << b << ": " << sb::format_diff(*d);
  }
}

// The share of pixels (0..1) differing by more than 2/255 in some channel.
inline double share_different(const fs::path& a, const fs::path& b) {
  auto d = diff_pngs(a, b, 2);
  return d ? d->share_over : 0.0;
}

}  // namespace sbrt_test
