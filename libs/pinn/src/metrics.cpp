#include "tf/pinn/metrics.hpp"

#include <cmath>
#include <stdexcept>

#include "tf/dynamics/mixer.hpp"

namespace tf::pinn {

double torque_combination(std::span<const double> u4, int axis) {
  const auto& sign = axis == 0 ? dynamics::kRollSign : axis == 1 ? dynamics::kPitchSign : dynamics::kYawSign;
  double s = 0.0;
  for (std::size_t j = 0; j < 4; ++j) s += sign[j] * u4[j];
  return s;
}

AxisSeries axis_series(const dataset::FeatureTable& table, std::span<const double> y, int axis) {
  if (y.size() != table.rows() * 4) throw std::invalid_argument("axis_series: expected rows x 4 values");
  AxisSeries s;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    s.angular_acceleration.push_back(table.feature(r, dataset::column::kAngularAccelBody + static_cast<std::size_t>(axis)));
    s.torque_combination.push_back(torque_combination(y.subspan(r * 4, 4), axis));
  }
  return s;
}

namespace {

double standard_deviation(const std::vector<double>& v) {
  double mean = 0.0;
  for (double x : v) mean += x / static_cast<double>(v.size());
  double var = 0.0;
  for (double x : v) var += (x - mean) * (x - mean) / static_cast<double>(v.size() - 1);
  return std::sqrt(var);
}

void scale(std::vector<double>& v, double sd) {
  if (!(sd > 0.0)) return;
  for (double& x : v) x /= sd;
}

}  // namespace

Evaluation evaluate(const dataset::FeatureTable& table, std::span<const double> predictions) {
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
    auto label = axis_series(table, table.labels, axis);
    auto pred = axis_series(table, predictions, axis);
    const double sd_x = standard_deviation(label.angular_acceleration);
    const double sd_y = standard_deviation(label.torque_combination);
    scale(label.angular_acceleration, sd_x);
    scale(pred.angular_acceleration, sd_x);
    scale(label.torque_combination, sd_y);
    scale(pred.torque_combination, sd_y);
    auto& a = e.axes[static_cast<std::size_t>(axis)];
    a.label = confidence_ellipse(label.angular_acceleration, label.torque_combination);
    a.prediction = confidence_ellipse(pred.angular_acceleration, pred.torque_combination);
    a.dm_deg = slope_difference_deg(a.label, a.prediction);
  }
  return e;
}

}  // namespace tf::pinn
