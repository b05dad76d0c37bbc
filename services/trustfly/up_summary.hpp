#pragma once
// `trustfly up`'s summary once the set is stopped: the result, the tracking metrics as
// `trustfly sim` prints them, the notes (partial runs, crashes, refused setpoints, loop
// figures) and every service's end and memory; text, or one JSON object with --json.
#include <vector>

#include "run_monitor.hpp"
#include "tf/launch/supervision.hpp"
#include "up_run.hpp"
#include "up_setup.hpp"

namespace tf::cli {

/// Prints the summary; returns the exit code of `trustfly up` (0 finished, 1 failed,
/// 128 + signal when stopped, 3 when the vehicle diverged, as `trustfly sim`).
int print_up_summary(const UpOptions& options, const UpSetup& setup, const launch::Supervision& machine,
                     const std::vector<ServiceRecord>& records, RunMonitor& monitor);

}  // namespace tf::cli
