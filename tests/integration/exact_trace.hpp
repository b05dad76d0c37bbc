#pragma once
// The bit-for-bit check of a distributed lockstep run: the exact (hex-float) trace the
// plant wrote with --trace equals the embedded run's (tf::sim::write_exact_trace).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tf/sim/run_record.hpp"

namespace tf::testing {

/// The trace file `trace` holds a header and the initial row plus `step_count` steps
/// (step_count + 2 lines) and each line equals the embedded rows' (a failure names the
/// first differing line). Removes the file. Fatal failures: call it inside
/// ASSERT_NO_FATAL_FAILURE.
inline void expect_trace_equals_embedded(const std::string& trace, const std::vector<sim::StepRecord>& embedded_rows,
                                         std::uint64_t step_count) {
  std::ostringstream expected;
  sim::write_exact_trace(expected, embedded_rows);
  std::string distributed;
  {
    std::ifstream in(trace);
    std::stringstream s;
    s << in.rdbuf();
    distributed = s.str();
  }
  std::filesystem::remove(trace);
  ASSERT_EQ(std::count(distributed.begin(), distributed.end(), '\n'), static_cast<long>(step_count + 2));
  // Line by line, so a failure names the first differing step.
  std::istringstream a(expected.str()), b(distributed);
  std::string la, lb;
  for (int line = 0; std::getline(a, la) && std::getline(b, lb); ++line) {
    ASSERT_EQ(la, lb) << "first difference at trace line " << line;
  }
}

}  // namespace tf::testing
