// Elapsed time in milliseconds: how the runtime, the tool and the benchmarks time everything.
#pragma once

#include <chrono>

namespace sbrt {

using Clock = std::chrono::steady_clock;

inline double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace sbrt
