#pragma once
// The tracking metrics of a run (MAE, RMSE, max and final error per NED axis), kept as
// running sums so a service can measure a run of any length in constant memory. The
// sums are exact (ExactSum): the result does not depend on the order the states were
// added in and equals tracking_metrics() over the same rows bit for bit.
#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "tf/sim/exact_sum.hpp"
#include "tf/sim/run_record.hpp"

namespace tf::sim {

class TrackingAccumulator {
 public:
  /// One step: the true position and the reference at the same time (NED, m). Steps
  /// may come in any order; the final error is the one of the largest step.
  void add(std::uint64_t step, const Eigen::Vector3d& position_ned_m, const Eigen::Vector3d& reference_ned_m);
  void add(const StepRecord& row) { add(row.step, row.truth.position_ned_m, row.reference_position_ned_m); }

  TrackingMetrics metrics() const;
  std::size_t samples() const { return samples_; }
  /// Smallest and largest step added (0 when empty).
  std::uint64_t first_step() const { return first_step_; }
  std::uint64_t last_step() const { return last_step_; }
  void reset() { *this = TrackingAccumulator{}; }

 private:
  std::array<ExactSum, 3> abs_sum_{}, sq_sum_{};
  double max_error_m_ = 0.0;
  double final_error_m_ = 0.0;  ///< of the largest step
  std::size_t samples_ = 0;
  std::uint64_t first_step_ = 0, last_step_ = 0;
  bool finite_ = true;
};

}  // namespace tf::sim
