#pragma once
#include <chrono>
#include <cstdint>

namespace tf::core {
/// CLOCK_REALTIME in ns since the Unix epoch: the `source_wall_time_ns` of every sample.
inline std::int64_t wall_time_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}
}  // namespace tf::core
