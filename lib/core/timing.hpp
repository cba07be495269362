// Stage timings for --json (milliseconds of wall time, steady clock).
#pragma once

#include <chrono>

namespace vitrail {

using Clock = std::chrono::steady_clock;

inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

} // namespace vitrail
