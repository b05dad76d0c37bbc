#pragma once
// `trustfly up` while the set runs: carries out the launcher's decisions
// (tf::launch::Supervision) with its processes (tf::launch::Processes) and feeds back
// what happened — exits, the heartbeats and foreign writers the run monitor sees on DDS,
// stop signals, time — until the run is over and every process it started is stopped.
#include <optional>
#include <string>
#include <vector>

#include "run_monitor.hpp"
#include "tf/deploy/manifest.hpp"
#include "tf/launch/processes.hpp"
#include "tf/launch/supervision.hpp"

namespace tf::cli {

/// The process side of one service over the run, for the summary.
struct ServiceRecord {
  std::optional<launch::ExitStatus> last_exit;
  double peak_rss_mb = 0.0;  ///< over all its runs
  launch::RssTrend rss;      ///< of its last run
  /// ", peak RSS 12.3 MB (...)", or "" if it never ended.
  std::string memory_text() const;
};

/// Runs the set of `manifest` (the processes were added in manifest order) to its end;
/// returns what each service's processes did.
std::vector<ServiceRecord> supervise_run(const deploy::Manifest& manifest, launch::Supervision& machine,
                                         launch::Processes& processes, RunMonitor& monitor,
                                         ForeignWriterWatch& foreign);

}  // namespace tf::cli
