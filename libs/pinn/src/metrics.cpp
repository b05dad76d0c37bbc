#include "tf/pinn/metrics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tf/dynamics/mixer.hpp"

namespace tf::pinn {

double torque_combination(std::span<const double> u4, int axis) {
  const auto& sign = axis == 0 ? dynamics::kRollSign : axis == 1 ? dynamics::kPitchSign : dynamics::kYawSign;
  double s = 0.0;
  for (std::size_t j = 0; j < 4; ++j) s += sign[j] * u4[j];
  return s;
}

AxisScale AxisScale::from_vehicle(const dynamics::VehicleParams& v) {
  // (2.4) with w_j^2 = u_j w_max^2: tau_x = c_T l w_max^2 tau_x(u), tau_z = c_Q w_max^2 tau_z(u).
  const double w2 = v.rotor.max_speed_radps * v.rotor.max_speed_radps;
  AxisScale s;
  s.radps2_per_unit[0] = v.rotor.thrust_coefficient_N_per_radps2 * w2 * v.moment_arm_m / v.inertia_kgm2(0, 0);
  s.radps2_per_unit[1] = v.rotor.thrust_coefficient_N_per_radps2 * w2 * v.moment_arm_m / v.inertia_kgm2(1, 1);
  s.radps2_per_unit[2] = v.rotor.torque_coefficient_Nm_per_radps2 * w2 / v.inertia_kgm2(2, 2);
  return s;
}

AxisSeries axis_series(const dataset::FeatureTable& table, std::span<const double> y, int axis, const AxisScale& scale) {
  if (y.size() != table.rows() * 4) throw std::invalid_argument("axis_series: expected rows x 4 values");
  AxisSeries s;
  const double k = scale.radps2_per_unit[static_cast<std::size_t>(axis)];
  for (std::size_t r = 0; r < table.rows(); ++r) {
    s.angular_acceleration.push_back(
        table.feature(r, dataset::column::kAngularAccelBody + static_cast<std::size_t>(axis)));
    s.commanded_acceleration.push_back(k * torque_combination(y.subspan(r * 4, 4), axis));
  }
  return s;
}

Evaluation evaluate(const dataset::FeatureTable& table, std::span<const double> predictions, const AxisScale& scale) {
  if (predictions.size() != table.labels.size())
    throw std::invalid_argument("evaluate: " + std::to_string(predictions.size()) + " predictions for " +
                                std::to_string(table.labels.size()) + " labels");
  if (table.rows() < 2) throw std::invalid_argument("evaluate: need at least 2 rows");
  Evaluation e;
  double abs_sum = 0.0;
  double sq_sum = 0.0;
  for (std::size_t i = 0; i < predictions.size(); ++i) {
    const double d = table.labels[i] - predictions[i];
    abs_sum += std::abs(d);
    sq_sum += d * d;
  }
  e.mean_abs_error = abs_sum / static_cast<double>(predictions.size());
  e.rmse = std::sqrt(sq_sum / static_cast<double>(predictions.size()));
  for (int axis = 0; axis < 3; ++axis) {
    const auto label = axis_series(table, table.labels, axis, scale);
    const auto pred = axis_series(table, predictions, axis, scale);
    auto& a = e.axes[static_cast<std::size_t>(axis)];
    a.label = confidence_ellipse(label.angular_acceleration, label.commanded_acceleration);
    a.prediction = confidence_ellipse(pred.angular_acceleration, pred.commanded_acceleration);
    a.dm_deg = slope_difference_deg(a.label, a.prediction);
  }
  return e;
}

}  // namespace tf::pinn
