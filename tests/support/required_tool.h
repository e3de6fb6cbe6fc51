// A tool a test needs (glslangValidator, Xvfb, node with ajv) is missing: in CI (CI=true, as
// CI sets it) that fails the test, because scripts/deps.sh installs every such tool and a
// skipped check would leave the suite green without it; on a developer's machine it skips.
// One rule for every such test: SB_REQUIRE_TOOL(present, "what").
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace sb::test {

inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

// Whether `command` exits 0 (through the shell, its output discarded).
inline bool command_succeeds(const std::string& command) {
  return std::system((command + " >/dev/null 2>&1").c_str()) == 0;
}

}  // namespace sb::test

// Returns from the test (failed in CI, skipped elsewhere) when `present` is false.
#define SB_REQUIRE_TOOL(present, what)                                                        \
  do {                                                                                        \
    if (!(present)) {                                                                         \
      if (::sb::test::in_ci()) {                                                              \
        FAIL() << (what) << " is missing; CI=true requires it (scripts/deps.sh installs it)"; \
      }                                                                                       \
      GTEST_SKIP() << (what) << " is not installed";                                          \
    }                                                                                         \
  } while (0)
