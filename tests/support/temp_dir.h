// A fresh, empty temporary folder per call (mkdtemp): tests that run at once, under
// `ctest -j` or from two clones, never share one.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <string>
#include <vector>

namespace sb::test {

inline std::filesystem::path fresh_temp_dir(const std::string& stem) {
  std::string pattern = (std::filesystem::temp_directory_path() / (stem + "_XXXXXX")).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) return {};
  return std::filesystem::path(buf.data());
}

}  // namespace sb::test
