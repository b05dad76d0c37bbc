#pragma once
// The one reader of trustfly run logs (from trustfly-logger, `trustfly sim --out` or
// `trustfly dataset`): the MCAP file decoded back into the per-step rows of the embedded
// runner (sim::StepRecord), so every tool computes its metrics with the code `trustfly
// sim` uses. The report reads the rows; model training and the analysis read their
// views of them (training_log.hpp, analysis_log.hpp). One vehicle: the one asked for, or
// the first vehicle_id seen; other vehicles' samples are counted and skipped. A fleet's
// log (one file, every vehicle): read_fleet_log gives each vehicle's run.
//
// Rows follow trustfly/state/true (one per step, in step order; a repeated step keeps
// the last sample), or trustfly/state/measured in a log without the truth (has_truth
// false). The other topics fill the row of their step:
//   state/measured      measured state
//   reference/setpoint  reference position and yaw; without it the reference is rebuilt
//                       from controller/status as p_measured - e_p (e_p = p - p_d, 5.8a)
//   actuator/command    command (not on the last step, as in the run record)
//   disturbance/wrench  total wrench, thrust ratio, wind (not on the last step either)
//   controller/status   mass and inertia estimates, |e_R| as the attitude error angle,
//                       the readout version in use (snapshot_version_applied)
//   learner/residual    ESN prediction y[k] (5.12); the label (5.5) of step k, which the
//                       learner reports with step k+1
// `logged` keeps, per row, what the row leaves out: the last step's command and wrench
// and every wrench's per-source components. learner/esn_weights are kept whole.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tf/analysis/flight_log.hpp"
#include "tf/runlog/description.hpp"
#include "tf/sim/run_record.hpp"
#include "tf/sim/step_values.hpp"

namespace tf::runlog {

enum class ReferenceSource { kNone, kSetpointTopic, kControllerStatus };

/// What one row's step logged, as decoded.
struct LoggedStep {
  bool measured = false;  ///< trustfly/state/measured (in rows[i].measured)
  std::optional<sim::ActuatorCommand> command;
  std::optional<sim::DisturbanceWrench> wrench;
  /// The controller's full inertia estimate (zero without controller/status).
  Eigen::Matrix3d inertia_estimate_kgm2 = Eigen::Matrix3d::Zero();
};

struct LoggedRun {
  std::string file;
  std::optional<RunDescription> run;  ///< the "trustfly_run" metadata, if recorded
  std::string controller;             ///< from the metadata, else the commands' controller_id
  std::uint32_t vehicle_id = 0;
  std::vector<sim::StepRecord> rows;
  std::vector<LoggedStep> logged;  ///< per row
  /// learner/esn_weights of the vehicle, in log order.
  std::vector<analysis::LoggedSnapshot> snapshots;
  /// Which topics filled the rows (per row flags collapsed: present on any step).
  bool has_truth = false, has_measured = false, has_command = false, has_disturbance = false, has_status = false,
       has_residual = false;
  ReferenceSource reference = ReferenceSource::kNone;
  std::uint64_t other_vehicle_samples = 0;
  /// Every vehicle_id with samples on trustfly/state/true or /measured, ascending.
  std::vector<std::uint32_t> vehicles_in_file;
  /// Steps between the first and the last row with no sample (a logger that joined late
  /// or lost samples); the first row's step tells a late start.
  std::uint64_t missing_steps = 0;
  /// Message count per topic name, as found in the file (every vehicle).
  std::map<std::string, std::uint64_t> topic_counts;

  /// "trustfly/a, trustfly/b" (or "none"): for errors that name what a file holds.
  std::string topics_in_file() const;
};

/// Reads and decodes the whole log, for `vehicle_id` or the first vehicle seen. Errors
/// (format, CDR, a log with neither trustfly/state/true nor trustfly/state/measured, a
/// `vehicle_id` the file has no states of: the error lists the vehicles it has) throw
/// std::runtime_error naming the file and, for a damaged sample, its topic and sequence
/// number.
LoggedRun read_run_log(const std::string& file, std::optional<std::uint32_t> vehicle_id = std::nullopt);

/// Every vehicle's run of the log (each vehicle with state samples, ascending id), in one
/// pass over the file; errors as read_run_log.
std::vector<LoggedRun> read_fleet_log(const std::string& file);

/// "1, 2, 5" (or "none").
std::string vehicle_list(const std::vector<std::uint32_t>& ids);

/// Only the "trustfly_run" metadata of a log (none when it was not recorded).
std::optional<RunDescription> read_run_description(const std::string& file);

}  // namespace tf::runlog
