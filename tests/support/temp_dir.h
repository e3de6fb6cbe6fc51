// Temporary folders for tests: each one fresh and empty (mkdtemp), so tests that run at once,
// under `ctest -j` or from two clones, never share one, and a leftover from an earlier run can
// never pass or fail a test; and each removed afterwards. One helper for every test:
//  - ScopedTempDir: removed when it goes out of scope;
//  - fresh_temp_dir(): removed when the test process exits;
//  - kept_temp_dir(): kept, for a failure's images that a person is told to look at.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>
#include <vector>

namespace sb::test {

// A new empty folder under the system temp dir, or an empty path when none could be made.
inline std::filesystem::path kept_temp_dir(const std::string& stem) {
  std::string pattern = (std::filesystem::temp_directory_path() / (stem + "_XXXXXX")).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) return {};
  return std::filesystem::path(buf.data());
}

class ScopedTempDir {
 public:
  explicit ScopedTempDir(const std::string& stem) : path_(kept_temp_dir(stem)) {}
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;
  ScopedTempDir(ScopedTempDir&& other) noexcept : path_(std::move(other.path_)) {
    other.path_.clear();
  }
  ~ScopedTempDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  operator const std::filesystem::path&() const { return path_; }  // NOLINT: reads as a path
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// A new empty folder that lives until the test process exits (for fixtures shared by a
// process's tests, and helpers that return a path).
inline std::filesystem::path fresh_temp_dir(const std::string& stem) {
  static std::mutex mutex;
  static std::vector<ScopedTempDir> dirs;  // destroyed, and so removed, at exit
  ScopedTempDir dir(stem);
  std::filesystem::path p = dir.path();
  if (p.empty()) return p;
  std::lock_guard<std::mutex> lock(mutex);
  dirs.push_back(std::move(dir));
  return p;
}

}  // namespace sb::test
