#include "tf/estimation/state_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "tf/dynamics/sensors.hpp"

namespace tf::estimation {
namespace {

/// Enough ticks for the slowest fix to land inside the history, plus one fix period.
std::uint32_t history_ticks_for(const sensors::SensorSuiteParams& suite) {
  const double f = suite.imu.sample_rate_hz;
  double reach_s = 0.0;
  if (suite.has_position) reach_s = suite.position.latency_s + 1.0 / suite.position.rate_hz;
  return static_cast<std::uint32_t>(std::ceil(reach_s * f)) + 2;
}

}  // namespace

EskfParams eskf_params_for(const sensors::SensorSuiteParams& suite, double gravity_mps2) {
  EskfParams p;
  p.imu_period_s = suite.imu.period_s();
  p.gravity_mps2 = gravity_mps2;
  p.noise.gyro_noise_density_radps_per_sqrt_hz = suite.imu.gyro_noise_density_radps_per_sqrt_hz;
  p.noise.accel_noise_density_mps2_per_sqrt_hz = suite.imu.accel_noise_density_mps2_per_sqrt_hz;
  p.noise.gyro_bias_random_walk_radps_per_sqrt_s = suite.imu.gyro_bias_random_walk_radps_per_sqrt_s;
  p.noise.accel_bias_random_walk_mps2_per_sqrt_s = suite.imu.accel_bias_random_walk_mps2_per_sqrt_s;
  p.noise.barometer_bias_random_walk_m_per_sqrt_s =
      suite.has_barometer ? suite.barometer.bias_random_walk_m_per_sqrt_s : 0.0;
  p.history_ticks = history_ticks_for(suite);
  return p;
}

void InitialUncertainty::validate() const {
  params::check_fields<InitialUncertainty>(*this, kInitialUncertaintyFields, "estimator.");
}

ErrorMatrix initial_covariance(const sensors::SensorSuiteParams& suite, const InitialUncertainty& initial) {
  ErrorVector sigma;
  sigma.segment<3>(kIdxP).setConstant(initial.position_m);
  sigma.segment<3>(kIdxV).setConstant(initial.velocity_mps);
  sigma.segment<3>(kIdxTheta) = Eigen::Vector3d(initial.tilt_rad, initial.tilt_rad, initial.yaw_rad);
  // A bias the filter does not know at all still gets a small variance, so P stays
  // positive definite.
  sigma.segment<3>(kIdxBg).setConstant(std::max(suite.imu.gyro_turn_on_bias_std_radps, 1e-6));
  sigma.segment<3>(kIdxBa).setConstant(std::max(suite.imu.accel_turn_on_bias_std_mps2, 1e-5));
  sigma(kIdxBaro) = suite.has_barometer ? std::max(suite.barometer.turn_on_bias_std_m, 1e-3) : 1e-3;
  return sigma.cwiseProduct(sigma).asDiagonal();
}

namespace {

NavState initial_estimate(const dynamics::RigidBodyState& start_pose, const ErrorMatrix& P0, std::uint64_t seed) {
  NavState x;
  x.position_ned_m = start_pose.position_ned_m;
  x.velocity_ned_mps = start_pose.velocity_ned_mps;
  x.R_ned_from_body = start_pose.R_ned_from_body;
  // The truth is x (+) e with e ~ N(0, P0); the biases the suite drew are not known to
  // the filter, whose bias estimates start at zero, so only p, v, theta get an offset.
  dynamics::GaussianSampler gaussian(seed);
  ErrorVector e = ErrorVector::Zero();
  for (int i = 0; i < kIdxBg; ++i) e(i) = std::sqrt(P0(i, i)) * gaussian.next();
  return boxplus(x, -e);
}

}  // namespace

StateEstimator::StateEstimator(const sensors::SensorSuiteParams& suite, double gravity_mps2,
                               const dynamics::RigidBodyState& start_pose, std::uint64_t filter_seed,
                               const InitialUncertainty& initial)
    : filter_(eskf_params_for(suite, gravity_mps2),
              initial_estimate(start_pose, initial_covariance(suite, initial), filter_seed),
              initial_covariance(suite, initial), 0) {}

void StateEstimator::on_aiding(const sensors::AidingMeasurement& z) {
  if (filter_.update(z) != UpdateOutcome::kFused) return;
  const auto i = static_cast<std::size_t>(z.kind);
  nis_.nis_sum[i] += filter_.last_nis();
  nis_.dof_sum[i] += filter_.last_nis_dof();
  ++nis_.count[i];
}

dynamics::RigidBodyState StateEstimator::estimate() const {
  dynamics::RigidBodyState s;
  const NavState& x = filter_.state();
  s.position_ned_m = x.position_ned_m;
  s.velocity_ned_mps = x.velocity_ned_mps;
  s.R_ned_from_body = x.R_ned_from_body;
  s.angular_velocity_body_radps = filter_.angular_velocity_body_radps();
  return s;
}

}  // namespace tf::estimation
