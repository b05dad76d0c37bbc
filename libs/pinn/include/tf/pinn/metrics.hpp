#pragma once
// Evaluation of an inverse-dynamics model on a table (thesis Table 3.3):
//   |dy|   mean over samples and rotors of |y - y_hat| (normalised rotor commands)
//   dm_i   |angle(CCE label) - angle(CCE prediction)| in degrees for i = roll, pitch, yaw,
// where the CCE of axis i is drawn over (w_dot_i, tau_i(u)) and tau_i(u) = sum_j s_ij u_j
// is the rotor-command combination that produces the torque about axis i (the signs of
// the mixer rows (2.4)). Fig. 3.2 draws w_dot against "the PWM signals utilised to
// generate such acceleration"; the signed sum is that quantity for four rotors.
// The angle of an ellipse depends on the units of its two axes, and the thesis does not
// say which it used. We put both in rad/s^2: tau_i(u) is multiplied by the torque per unit
// command over the inertia, c_T w_max^2 l / J_ii (roll, pitch) and c_Q w_max^2 / J_zz
// (yaw), i.e. the angular acceleration the linearised model (3.2) expects from that
// command. Points of the linearised model then lie on the 45 deg line; the labels deviate
// from it by drag, motor lag and ground effect. (Standardising both axes instead would
// pin every ellipse at +-45 deg.)
#include <array>
#include <span>
#include <vector>

#include "tf/dataset/feature_table.hpp"
#include "tf/dynamics/vehicle_params.hpp"
#include "tf/pinn/cce.hpp"

namespace tf::pinn {

inline constexpr std::array<const char*, 3> kAxisNames = {"roll", "pitch", "yaw"};

/// tau_axis(u) for a row of four normalised commands (axis 0 roll, 1 pitch, 2 yaw).
double torque_combination(std::span<const double> u4, int axis);

/// rad/s^2 per unit of tau_axis(u), from the vehicle (see above).
struct AxisScale {
  std::array<double, 3> radps2_per_unit{1.0, 1.0, 1.0};
  static AxisScale from_vehicle(const dynamics::VehicleParams& vehicle);
};

struct AxisConsistency {
  ConfidenceEllipse label;       ///< (w_dot_i, scaled tau_i(y)), rad/s^2
  ConfidenceEllipse prediction;  ///< (w_dot_i, scaled tau_i(y_hat)), rad/s^2
  double dm_deg = 0.0;
};

struct Evaluation {
  double mean_abs_error = 0.0;  ///< |dy|
  double rmse = 0.0;
  std::array<AxisConsistency, 3> axes;
};

/// `predictions` is row-major rows x 4 like table.labels.
Evaluation evaluate(const dataset::FeatureTable& table, std::span<const double> predictions, const AxisScale& scale);

/// The (w_dot_i, scaled tau_i) series of one axis, both rad/s^2 (plots, PCC of Fig. 3.2).
struct AxisSeries {
  std::vector<double> angular_acceleration;
  std::vector<double> commanded_acceleration;
};
AxisSeries axis_series(const dataset::FeatureTable& table, std::span<const double> labels_or_predictions, int axis,
                       const AxisScale& scale);

}  // namespace tf::pinn
