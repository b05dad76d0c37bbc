#pragma once
// The feature/label table of thesis Sec. 3.3.1: per sample
//   x = (v_dot', w_dot', v', w', phi, theta, sin psi, cos psi) (+ altitude for D2)
// which is 16 numbers (the thesis writes R^15; its own list has 3+3+3+3+4 = 16 entries),
//   y = (u_1, u_2, u_3, u_4), the normalised rotor commands,
// with v, v_dot in NED (m/s, m/s^2), w, w_dot in the body FRD frame (rad/s, rad/s^2) and
// ZYX Euler angles. u_i = (w_cmd,i / w_max)^2 in [0, 1] is AirSim's dimensionless PWM:
// its rotor thrust is u * T_max, so u is the thrust fraction (see docs/pinn.md).
#include <cstddef>
#include <string>
#include <vector>

#include "tf/dynamics/vehicle_params.hpp"
#include "tf/sim/run_record.hpp"

namespace tf::dataset {

/// Column indices of the standard feature layout (altitude, if present, is column 15).
namespace column {
inline constexpr std::size_t kAccelerationNed = 0;      // v_dot x, y, z
inline constexpr std::size_t kAngularAccelBody = 3;     // w_dot x, y, z  (roll, pitch, yaw axes)
inline constexpr std::size_t kVelocityNed = 6;
inline constexpr std::size_t kAngularVelBody = 9;
inline constexpr std::size_t kRoll = 12;
inline constexpr std::size_t kPitch = 13;
inline constexpr std::size_t kSinYaw = 14;
inline constexpr std::size_t kCosYaw = 15;
inline constexpr std::size_t kAltitude = 16;       // with FeatureOptions::altitude_feature
inline constexpr std::size_t kBaseFeatures = 16;
}  // namespace column

struct FeatureTable {
  std::vector<std::string> feature_names;
  std::vector<std::string> label_names;  ///< u1 .. u4
  std::vector<double> time_s;            ///< sample time, per row
  std::vector<double> features;          ///< row-major, rows x feature_names.size()
  std::vector<double> labels;            ///< row-major, rows x 4

  std::size_t rows() const { return time_s.size(); }
  std::size_t feature_count() const { return feature_names.size(); }
  std::size_t label_count() const { return label_names.size(); }
  double feature(std::size_t row, std::size_t col) const { return features[row * feature_count() + col]; }
  double label(std::size_t row, std::size_t col) const { return labels[row * label_count() + col]; }
  /// Rows [begin, end) as a new table.
  FeatureTable slice(std::size_t begin, std::size_t end) const;
  /// Throws std::invalid_argument if the sizes disagree or a value is not finite.
  void validate() const;
};

struct FeatureOptions {
  double sample_period_s = 0.05;  ///< thesis Sec. 3.4.2: fixed sampling time 0.05 s
  double settle_s = 2.0;          ///< leading time dropped (take-off transient)
  bool altitude_feature = false;  ///< D2: altitude above ground as an extra input
  /// Not in (3.1): append the four rotors' speeds at the sample time as
  /// (w_i / w_max)^2 (what ESC telemetry reports). With a motor lag the command of a step
  /// is not a function of the state and the acceleration alone: the acceleration over the
  /// step mixes the new command with the rotor speeds it starts from (docs/pinn.md).
  bool rotor_speed_feature = false;
  /// Where the features come from: the true state, or the state the controller saw
  /// (the scenario's sensor suite and estimator: sensor noise on the features). The
  /// accelerations are then differences of the measured velocities and rates.
  enum class Source { kTruth, kMeasured } source = Source::kTruth;
  void validate(double control_period_s) const;
};

/// Names of the features for the chosen options, in column order.
std::vector<std::string> feature_names(bool altitude_feature, bool rotor_speed_feature = false);

/// Builds the table from a run: every sample_period_s (a whole number of control periods)
/// after settle_s, accelerations by the forward difference over one control period (the
/// acceleration the command of that step produces) and the command of that step as label.
FeatureTable build_feature_table(const std::vector<sim::StepRecord>& rows, const dynamics::VehicleParams& vehicle,
                                 double control_period_s, const FeatureOptions& options);

}  // namespace tf::dataset
