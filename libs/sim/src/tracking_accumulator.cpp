#include "tf/sim/tracking_accumulator.hpp"

#include <cmath>

namespace tf::sim {

void TrackingAccumulator::add(std::uint64_t step, const Eigen::Vector3d& position_ned_m,
                              const Eigen::Vector3d& reference_ned_m) {
  const Eigen::Vector3d e = position_ned_m - reference_ned_m;
  if (samples_ == 0 || step < first_step_) first_step_ = step;
  if (samples_ == 0 || step >= last_step_) {
    last_step_ = step;
    final_error_m_ = e.norm();
  }
  ++samples_;
  if (!e.allFinite()) {
    finite_ = false;
    return;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const double ei = e[static_cast<Eigen::Index>(i)];
    abs_sum_[i].add(std::abs(ei));
    sq_sum_[i].add(ei * ei);
  }
  max_error_m_ = std::max(max_error_m_, e.norm());
}

TrackingMetrics TrackingAccumulator::metrics() const {
  TrackingMetrics m;
  m.samples = samples_;
  if (samples_ == 0) return m;
  m.finite = finite_;
  // Every row counts in n, also a diverged one (which makes the metrics infinite).
  const double n = static_cast<double>(samples_);
  for (std::size_t i = 0; i < 3; ++i) {
    m.mae_m[i] = finite_ ? abs_sum_[i].value() / n : INFINITY;
    m.rmse_m[i] = finite_ ? std::sqrt(sq_sum_[i].value() / n) : INFINITY;
  }
  m.max_error_m = finite_ ? max_error_m_ : INFINITY;
  m.final_error_m = finite_ ? final_error_m_ : INFINITY;
  return m;
}

}  // namespace tf::sim
