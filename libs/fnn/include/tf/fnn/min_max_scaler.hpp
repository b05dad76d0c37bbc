#pragma once
// Per-channel affine map of each value to [-1, 1] over the range seen in the training
// data, as MATLAB's mapminmax (the default input and output processing of its networks):
//   y = 2 (x - x_min) / (x_max - x_min) - 1.
// A channel that never changes (x_max - x_min below 1e-12 of its magnitude, or exactly
// 0) is passed through shifted to 0 (gain 1) instead of being divided by ~0; mapminmax
// does the same ("if x_max == x_min, y = x" up to the offset).
#include <Eigen/Core>

namespace tf::fnn {

class MinMaxScaler {
 public:
  MinMaxScaler() = default;
  /// From explicit ranges (e.g. a model file). Throws std::invalid_argument naming the
  /// channel if a bound is not finite or min > max.
  MinMaxScaler(const Eigen::VectorXd& min, const Eigen::VectorXd& max);

  /// Fits to the columns' range: `samples` is channels x count (count >= 1).
  static MinMaxScaler fit(const Eigen::Ref<const Eigen::MatrixXd>& samples);

  /// y = scaled x; sizes must match channel_count(). Allocation-free.
  void apply(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y) const;
  /// x = inverse of apply. Allocation-free.
  void invert(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> x) const;
  /// dx/dy per channel (the inverse map's gain), e.g. to express errors in raw units.
  const Eigen::VectorXd& inverse_gain() const { return inverse_gain_; }

  int channel_count() const { return static_cast<int>(min_.size()); }
  const Eigen::VectorXd& min() const { return min_; }
  const Eigen::VectorXd& max() const { return max_; }

 private:
  Eigen::VectorXd min_, max_;
  /// y = gain (x - min) + shift: shift -1 (to [-1, 1]), or 0 for a constant channel.
  Eigen::VectorXd gain_, inverse_gain_, shift_;
};

}  // namespace tf::fnn
