#pragma once
// An MCAP log of a run (from trustfly-logger or `trustfly sim --out`) decoded back into
// the per-step rows of the embedded runner (sim::StepRecord), so the tools compute
// metrics with the same code `trustfly sim` uses. One vehicle: the first vehicle_id seen
// on trustfly/state/true; other vehicles' samples are counted and skipped.
//
// Rows follow trustfly/state/true (one per step, in step order; a repeated step keeps
// the last sample). The other topics fill the row of their step:
//   state/measured      measured state
//   reference/setpoint  reference position and yaw; without it the reference is rebuilt
//                       from controller/status as p_measured - e_p (e_p = p - p_d, 5.8a)
//   actuator/command    command (not on the last step, as in the run record)
//   disturbance/wrench  total wrench, thrust ratio, wind; the per-source components
//   controller/status   mass and inertia estimates, |e_R| as the attitude error angle
//   learner/residual    ESN prediction y[k] (5.12); the label (5.5) of step k, which the
//                       learner reports with step k+1
//   controller/status   also the readout version in use (snapshot_version_applied)
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tf/bridge/messages.hpp"
#include "tf/service/run_log.hpp"
#include "tf/sim/run_record.hpp"

namespace tf::service {

enum class ReferenceSource { kNone, kSetpointTopic, kControllerStatus };

struct LoggedRun {
  std::string file;
  std::optional<RunDescription> run;  ///< the "trustfly_run" metadata, if recorded
  std::string controller;             ///< from the metadata, else the commands' controller_id
  std::uint32_t vehicle_id = 0;
  std::vector<sim::StepRecord> rows;
  /// Per row: the controller's full inertia estimate (zero without controller/status).
  std::vector<Eigen::Matrix3d> inertia_estimate_kgm2;
  /// Per row: the disturbance sources' shares (empty without disturbance/wrench).
  std::vector<std::vector<bridge::WrenchComponent>> components;
  /// Which topics filled the rows (per row flags collapsed: present on any step).
  bool has_measured = false, has_command = false, has_disturbance = false, has_status = false,
       has_residual = false;
  ReferenceSource reference = ReferenceSource::kNone;
  std::uint64_t esn_snapshots = 0;
  std::uint64_t other_vehicle_samples = 0;
  /// Steps between the first and the last row with no trustfly/state/true sample (a
  /// logger that joined late or lost samples); the first row's step tells a late start.
  std::uint64_t missing_steps = 0;
  /// Message count per topic name, as found in the file.
  std::map<std::string, std::uint64_t> topic_counts;
};

/// Reads and decodes the whole log; errors (format, CDR, a log without
/// trustfly/state/true) throw naming the file and, for record damage, the offset.
LoggedRun read_run_log(const std::string& file);

/// Only the "trustfly_run" metadata of a log (none when it was not recorded).
std::optional<RunDescription> read_run_description(const std::string& file);

}  // namespace tf::service
