#pragma once
// Writes an embedded run as an MCAP log in the logger's format (omgidl schemas, CDR
// messages as tf::dds::encode produces them, channel per topic): the three topics a
// model trains on (`trustfly model train`), from the run's rows after the flight. The
// writer of `trustfly sim --out` (services/common run_log.hpp) records every topic as a
// step observer during the flight; the two are yet to become one run-log writer.
#include <string>

#include "tf/sim/embedded_run.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::cli {

struct RunLogCounts {
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
};

/// Records state_true, actuator_command and disturbance_wrench of every control step,
/// log time = sim time.
RunLogCounts write_run_mcap(const std::string& path, const sim::ScenarioSpec& scenario, const sim::RunResult& run);

}  // namespace tf::cli
