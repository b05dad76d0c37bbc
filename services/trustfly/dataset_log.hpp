#pragma once
// Writes an embedded run as an MCAP log in the logger's format (omgidl schemas, CDR
// messages as tf::dds::encode produces them, channel per topic). Kept in one file so it
// can be replaced by the shared `trustfly sim --out` writer once that lands on main.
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
