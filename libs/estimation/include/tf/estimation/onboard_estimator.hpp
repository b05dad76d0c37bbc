#pragma once
// The sensors and the filter of one vehicle in one object, driven once per IMU tick from
// the truth: what a flight computer beside the vehicle computes (tests, benchmarks).
// The lockstep roles (libs/sim) keep the two halves apart, so the filter can run in its
// own service; both feed StateEstimator the same samples in the same order.
#include <cstdint>

#include "tf/dynamics/types.hpp"
#include "tf/estimation/state_estimator.hpp"
#include "tf/sensors/sensor_suite.hpp"

namespace tf::estimation {

class OnboardEstimator {
 public:
  /// suite_seed drives the sensors, filter_seed the initial estimation error.
  OnboardEstimator(const sensors::SensorSuiteParams& suite, double gravity_mps2, const dynamics::RigidBodyState& truth,
                   const Eigen::Vector3d& specific_force_body_mps2, std::uint64_t suite_seed, std::uint64_t filter_seed,
                   const InitialUncertainty& initial = {});

  /// One IMU tick (the next one): sample the sensors at the truth, propagate, fuse.
  void tick(const dynamics::RigidBodyState& truth, const Eigen::Vector3d& specific_force_body_mps2);

  dynamics::RigidBodyState estimate() const { return estimator_.estimate(); }
  const ErrorStateKalmanFilter& filter() const { return estimator_.filter(); }
  const sensors::SensorSuite& sensors() const { return suite_; }
  const NisTally& nis() const { return estimator_.nis(); }
  double imu_period_s() const { return suite_.imu_period_s(); }

 private:
  void feed();
  sensors::SensorSuite suite_;
  StateEstimator estimator_;
  std::uint64_t tick_ = 0;
};

}  // namespace tf::estimation
