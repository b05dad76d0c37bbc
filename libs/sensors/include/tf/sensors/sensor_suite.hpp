#pragma once
// The sensors of one vehicle, sampled from the true state once per IMU tick.
//
// Randomness: one tf::dynamics::GaussianSampler seeded by the caller. The turn-on biases
// take the first 7 numbers; then every tick draws the same 21 in a fixed order (IMU
// noise 6, IMU bias walks 6, barometer noise and drift 2, yaw 1, position fix 6), whether
// or not a sensor samples on that tick, so switching one sensor off or changing its
// rate leaves the others' noise unchanged.
#include <cstdint>
#include <deque>
#include <vector>

#include "tf/dynamics/sensors.hpp"
#include "tf/dynamics/types.hpp"
#include "tf/sensors/measurements.hpp"
#include "tf/sensors/sensor_params.hpp"

namespace tf::sensors {

class SensorSuite {
 public:
  /// Validates params (std::invalid_argument). Turn-on biases are drawn here.
  SensorSuite(const SensorSuiteParams& params, std::uint64_t seed);

  /// Samples every sensor at `tick` from the truth at t = tick / f_imu (ticks must
  /// increase by one). specific_force_body_mps2: the accelerometer's truth,
  /// R^T (a - g e3).
  void sample(std::uint64_t tick, const dynamics::RigidBodyState& truth,
              const Eigen::Vector3d& specific_force_body_mps2);

  const ImuSample& imu() const { return imu_; }
  /// Aiding measurements that reach the estimator at the last sampled tick (sampled at
  /// or before it). Their order carries no meaning: the estimator places each at its
  /// sample tick.
  const std::vector<AidingMeasurement>& delivered() const { return delivered_; }

  const SensorSuiteParams& params() const { return params_; }
  double imu_period_s() const { return imu_period_s_; }
  /// The current true biases (for tests and logs; the estimator never reads them).
  const Eigen::Vector3d& gyro_bias_radps() const { return gyro_bias_radps_; }
  const Eigen::Vector3d& accel_bias_mps2() const { return accel_bias_mps2_; }
  double barometer_bias_m() const { return baro_bias_m_; }

 private:
  bool in_dropout(double time_s) const;
  Eigen::Vector3d draw3();

  SensorSuiteParams params_;
  dynamics::GaussianSampler gaussian_;
  double imu_period_s_;
  long position_every_ticks_ = 1;
  long barometer_every_ticks_ = 1;
  long yaw_every_ticks_ = 1;
  std::uint64_t position_latency_ticks_ = 0;
  Eigen::Vector3d gyro_bias_radps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_mps2_ = Eigen::Vector3d::Zero();
  double baro_bias_m_ = 0.0;
  std::uint64_t last_tick_ = 0;
  bool started_ = false;
  ImuSample imu_;
  struct Pending {
    std::uint64_t delivery_tick;
    AidingMeasurement measurement;
  };
  std::deque<Pending> pending_;
  std::vector<AidingMeasurement> delivered_;
};

}  // namespace tf::sensors
