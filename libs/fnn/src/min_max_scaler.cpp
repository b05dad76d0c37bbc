#include "tf/fnn/min_max_scaler.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tf/params/checks.hpp"

namespace tf::fnn {

MinMaxScaler::MinMaxScaler(const Eigen::VectorXd& min, const Eigen::VectorXd& max) : min_(min), max_(max) {
  if (min.size() != max.size() || min.size() == 0) {
    throw std::invalid_argument("scaler: min and max must have the same, non-zero size (got " +
                                std::to_string(min.size()) + " and " + std::to_string(max.size()) + ")");
  }
  gain_.resize(min.size());
  inverse_gain_.resize(min.size());
  shift_.resize(min.size());
  for (Eigen::Index i = 0; i < min.size(); ++i) {
    const std::string field = "scaler channel " + std::to_string(i);
    params::require_finite(field + " min", min[i]);
    params::require_finite(field + " max", max[i]);
    if (min[i] > max[i]) params::fail_range(field + " max", ">= min " + std::to_string(min[i]), max[i]);
    const double range = max[i] - min[i];
    const double magnitude = std::max(std::abs(min[i]), std::abs(max[i]));
    const bool constant = range == 0.0 || range < 1e-12 * magnitude;
    gain_[i] = constant ? 1.0 : 2.0 / range;
    inverse_gain_[i] = 1.0 / gain_[i];
    shift_[i] = constant ? 0.0 : -1.0;
  }
}

MinMaxScaler MinMaxScaler::fit(const Eigen::Ref<const Eigen::MatrixXd>& samples) {
  if (samples.cols() == 0) throw std::invalid_argument("scaler: cannot fit to zero samples");
  return MinMaxScaler(samples.rowwise().minCoeff(), samples.rowwise().maxCoeff());
}

void MinMaxScaler::apply(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y) const {
  y = (gain_.array() * (x - min_).array() + shift_.array()).matrix();
}

void MinMaxScaler::invert(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> x) const {
  x = (inverse_gain_.array() * (y - shift_).array() + min_.array()).matrix();
}

}  // namespace tf::fnn
