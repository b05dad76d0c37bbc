#pragma once
// What the post-hoc analysis reads from a flight log, as plain values (decoded from the
// trustfly topics by the CLI; no DDS here). Frames and units: docs/conventions.md.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tf/esn/quadrotor_io.hpp"

namespace tf::analysis {

/// One trustfly/learner/esn_weights sample: a readout W_out (thesis 5.3, 5.14).
struct LoggedSnapshot {
  std::uint64_t step = 0;  ///< step at which it was published
  double sim_time_s = 0.0;
  std::uint64_t version = 0;
  std::uint64_t trained_through_step = 0;
  std::uint64_t reservoir_fingerprint = 0;
  int output_count = 0;
  int feature_count = 0;
  std::vector<double> weights_rowmajor;  ///< output_count x feature_count
};

/// One source's share of the disturbance (WrenchComponent).
struct LoggedComponent {
  std::string source;
  Eigen::Vector3d force_ned_N = Eigen::Vector3d::Zero();
};

/// One trustfly/disturbance/wrench sample.
struct LoggedDisturbance {
  std::uint64_t step = 0;
  double sim_time_s = 0.0;
  Eigen::Vector3d force_ned_N = Eigen::Vector3d::Zero();  ///< lumped f_a
  Eigen::Vector3d wind_velocity_ned_mps = Eigen::Vector3d::Zero();
  std::vector<LoggedComponent> components;
};

struct FlightLog {
  std::string source;  ///< file name, for messages
  /// trustfly/state/measured, one per control step: what the learner and the
  /// compensator drove their reservoirs with.
  std::vector<esn::StateSample> measured;
  std::vector<double> measured_time_s;
  std::vector<LoggedSnapshot> snapshots;
  std::vector<LoggedDisturbance> disturbances;

  /// Sorts every series by step and checks what the analysis relies on: measured steps
  /// consecutive and unique, snapshots with one shape and strictly increasing versions.
  /// Throws std::runtime_error naming the source, the topic and the step.
  void sort_and_check();
};

}  // namespace tf::analysis
