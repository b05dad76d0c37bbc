#include "tf/sensors/sensor_suite.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tf/math/so3.hpp"

namespace tf::sensors {

SensorSuite::SensorSuite(const SensorSuiteParams& params, std::uint64_t seed)
    : params_(params), gaussian_(seed), imu_period_s_(0.0) {
  params_.validate();
  const double f_imu = params_.imu.sample_rate_hz;
  imu_period_s_ = 1.0 / f_imu;
  position_every_ticks_ = ticks_per_sample(f_imu, params_.position.rate_hz);
  barometer_every_ticks_ = ticks_per_sample(f_imu, params_.barometer.rate_hz);
  yaw_every_ticks_ = ticks_per_sample(f_imu, params_.yaw.rate_hz);
  position_latency_ticks_ = static_cast<std::uint64_t>(std::llround(params_.position.latency_s * f_imu));
  gyro_bias_radps_ = params_.imu.gyro_turn_on_bias_std_radps * draw3();
  accel_bias_mps2_ = params_.imu.accel_turn_on_bias_std_mps2 * draw3();
  baro_bias_m_ = params_.barometer.turn_on_bias_std_m * gaussian_.next();
}

Eigen::Vector3d SensorSuite::draw3() {
  // Evaluation order fixed explicitly (function-argument order is unspecified in C++).
  const double x = gaussian_.next();
  const double y = gaussian_.next();
  const double z = gaussian_.next();
  return {x, y, z};
}

bool SensorSuite::in_dropout(double time_s) const {
  for (const auto& d : params_.position.dropouts) {
    if (time_s >= d.from_s && time_s < d.to_s) return true;
  }
  return false;
}

void SensorSuite::sample(std::uint64_t tick, const dynamics::RigidBodyState& truth,
                         const Eigen::Vector3d& specific_force_body_mps2) {
  if (started_ && tick != last_tick_ + 1) {
    throw std::invalid_argument("SensorSuite::sample: tick " + std::to_string(tick) + " after " +
                                std::to_string(last_tick_) + " (expected consecutive ticks)");
  }
  started_ = true;
  last_tick_ = tick;
  const double time_s = static_cast<double>(tick) * imu_period_s_;
  const double sqrt_rate = std::sqrt(params_.imu.sample_rate_hz);
  const double sqrt_period = std::sqrt(imu_period_s_);
  const auto& imu = params_.imu;

  // IMU: the bias at this tick, then white noise on top.
  const Eigen::Vector3d gyro_noise = draw3();
  const Eigen::Vector3d accel_noise = draw3();
  const Eigen::Vector3d gyro_walk = draw3();
  const Eigen::Vector3d accel_walk = draw3();
  imu_.tick = tick;
  imu_.angular_velocity_body_radps =
      truth.angular_velocity_body_radps + gyro_bias_radps_ + imu.gyro_noise_density_radps_per_sqrt_hz * sqrt_rate * gyro_noise;
  imu_.specific_force_body_mps2 =
      specific_force_body_mps2 + accel_bias_mps2_ + imu.accel_noise_density_mps2_per_sqrt_hz * sqrt_rate * accel_noise;
  gyro_bias_radps_ += imu.gyro_bias_random_walk_radps_per_sqrt_s * sqrt_period * gyro_walk;
  accel_bias_mps2_ += imu.accel_bias_random_walk_mps2_per_sqrt_s * sqrt_period * accel_walk;

  const double baro_noise = gaussian_.next();
  const double baro_walk = gaussian_.next();
  const double yaw_noise = gaussian_.next();
  const Eigen::Vector3d position_noise = draw3();
  const Eigen::Vector3d velocity_noise = draw3();

  delivered_.clear();
  const auto t = static_cast<long long>(tick);
  if (params_.has_barometer && t % barometer_every_ticks_ == 0) {
    AidingMeasurement m;
    m.kind = AidingKind::kHeightUp;
    m.sample_tick = tick;
    m.value.x() = -truth.position_ned_m.z() + baro_bias_m_ + params_.barometer.noise_std_m * baro_noise;
    m.noise_std.x() = params_.barometer.noise_std_m;
    delivered_.push_back(m);
  }
  baro_bias_m_ += params_.barometer.bias_random_walk_m_per_sqrt_s * sqrt_period * baro_walk;
  if (params_.has_yaw && t % yaw_every_ticks_ == 0) {
    AidingMeasurement m;
    m.kind = AidingKind::kYaw;
    m.sample_tick = tick;
    const double yaw = math::euler_zyx_from_rotation(truth.R_ned_from_body).z();
    m.value.x() = std::remainder(yaw + params_.yaw.noise_std_rad * yaw_noise, 2.0 * M_PI);
    m.noise_std.x() = params_.yaw.noise_std_rad;
    delivered_.push_back(m);
  }
  if (params_.has_position && t % position_every_ticks_ == 0 && !in_dropout(time_s)) {
    const auto& pos = params_.position;
    AidingMeasurement m;
    m.kind = AidingKind::kPositionNed;
    m.sample_tick = tick;
    m.value = truth.position_ned_m + pos.position_noise_std_m.cwiseProduct(position_noise);
    m.noise_std = pos.position_noise_std_m;
    pending_.push_back({tick + position_latency_ticks_, m});
    if (pos.provides_velocity) {
      m.kind = AidingKind::kVelocityNed;
      m.value = truth.velocity_ned_mps + pos.velocity_noise_std_mps.cwiseProduct(velocity_noise);
      m.noise_std = pos.velocity_noise_std_mps;
      pending_.push_back({tick + position_latency_ticks_, m});
    }
  }
  while (!pending_.empty() && pending_.front().delivery_tick <= tick) {
    delivered_.push_back(pending_.front().measurement);
    pending_.pop_front();
  }
}

}  // namespace tf::sensors
