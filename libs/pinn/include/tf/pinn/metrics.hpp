#pragma once
// Evaluation of an inverse-dynamics model on a table (thesis Table 3.3):
//   |dy|   mean over samples and rotors of |y - y_hat| (normalised rotor commands)
//   dm_i   |angle(CCE label) - angle(CCE prediction)| in degrees for i = roll, pitch, yaw,
// where the CCE of axis i is drawn over (w_dot_i, tau_i(u)) and tau_i(u) = sum_j s_ij u_j
// is the rotor-command combination that produces the torque about axis i (the signs of
// the mixer rows (2.4)). Fig. 3.2 draws w_dot against "the PWM signals utilised to
// generate such acceleration"; the signed sum is that quantity for four rotors.
// Both series are divided by the label's standard deviations before the ellipses are
// fitted, so the angle does not depend on the units (the thesis is silent; see docs/pinn.md).
#include <array>
#include <span>
#include <vector>

#include "tf/dataset/feature_table.hpp"
#include "tf/pinn/cce.hpp"

namespace tf::pinn {

inline constexpr std::array<const char*, 3> kAxisNames = {"roll", "pitch", "yaw"};

/// tau_axis(u) for a row of four normalised commands (axis 0 roll, 1 pitch, 2 yaw).
double torque_combination(std::span<const double> u4, int axis);

struct AxisConsistency {
  ConfidenceEllipse label;       ///< in standardised coordinates
  ConfidenceEllipse prediction;  ///< same scaling as the label
  double dm_deg = 0.0;
};

struct Evaluation {
  double mean_abs_error = 0.0;  ///< |dy|
  double rmse = 0.0;
  std::array<AxisConsistency, 3> axes;
};

/// `predictions` is row-major rows x 4 like table.labels.
Evaluation evaluate(const dataset::FeatureTable& table, std::span<const double> predictions);

/// The (w_dot_i, tau_i) series of one axis, raw (for plots and the PCC of Fig. 3.2).
struct AxisSeries {
  std::vector<double> angular_acceleration;
  std::vector<double> torque_combination;
};
AxisSeries axis_series(const dataset::FeatureTable& table, std::span<const double> labels_or_predictions, int axis);

}  // namespace tf::pinn
