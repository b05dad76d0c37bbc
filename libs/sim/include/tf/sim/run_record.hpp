#pragma once
// What one run leaves behind: a row per control step, and the tracking metrics.
#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "tf/sim/step_values.hpp"
#include "tf/dynamics/types.hpp"

namespace tf::sim {

struct StepRecord {
  std::uint64_t step = 0;
  double time_s = 0.0;
  dynamics::RigidBodyState truth;
  dynamics::RigidBodyState measured;
  Eigen::Vector3d reference_position_ned_m = Eigen::Vector3d::Zero();
  double reference_yaw_rad = 0.0;
  /// Command computed at this step (zero in the final row, which has none).
  ActuatorCommand command;
  dynamics::RotorSpeeds rotor_speed_radps{};
  dynamics::DisturbanceInput disturbance;
  double mass_estimate_kg = 0.0;
  Eigen::Vector3d inertia_estimate_diag_kgm2 = Eigen::Vector3d::Zero();
  double attitude_error_angle_rad = 0.0;
  double true_mass_kg = 0.0;
  /// Learning controllers (`esn`, `adaptive+esn`) only, zero otherwise. The
  /// compensation applied at this step (clipped; f_a_hat NED, tau_a_hat body, 5.10-5.11),
  /// the learner's unclipped prediction y[k] (5.12), the label (5.5) of this step (made
  /// one step later, from this row's and the next row's state) and the readout version
  /// in use.
  Eigen::Vector3d compensation_force_ned_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d compensation_torque_body_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d esn_prediction_force_ned_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d esn_prediction_torque_body_Nm = Eigen::Vector3d::Zero();
  bool esn_label_valid = false;
  Eigen::Vector3d esn_label_force_ned_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d esn_label_torque_body_Nm = Eigen::Vector3d::Zero();
  std::uint64_t esn_version = 0;
};

/// Position tracking error statistics of one run, per NED axis, over every row
/// (TrackingAccumulator computes them step by step).
struct TrackingMetrics {
  std::array<double, 3> mae_m{};
  std::array<double, 3> rmse_m{};
  double max_error_m = 0.0;    ///< max over rows of |p - p_ref|
  double final_error_m = 0.0;  ///< |p - p_ref| in the last row
  std::size_t samples = 0;
  bool finite = true;          ///< false if the vehicle diverged (NaN/inf)
};

TrackingMetrics tracking_metrics(const std::vector<StepRecord>& rows);

/// CSV with a header line; doubles with 17 significant digits (round-trip exact).
void write_csv(std::ostream& out, const std::vector<StepRecord>& rows);

/// Exact trace: per row the step, time, true and measured state (with all of R), the
/// command and the disturbance, as hexadecimal floats. Two runs agree bit for bit exactly
/// when their traces are equal text; the plant service writes this with --trace.
void write_exact_trace(std::ostream& out, const std::vector<StepRecord>& rows);
/// The same, a row at a time (a service streams its trace as it runs): the header line,
/// then one line per row. Neither allocates.
void write_exact_trace_header(std::ostream& out);
void write_exact_trace_row(std::ostream& out, const StepRecord& row);

/// True when both runs have identical rows, bit for bit (for lockstep equivalence).
bool identical(const std::vector<StepRecord>& a, const std::vector<StepRecord>& b, std::string* first_difference);

}  // namespace tf::sim
