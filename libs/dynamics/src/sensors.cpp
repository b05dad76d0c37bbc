#include "tf/dynamics/sensors.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "tf/math/so3.hpp"
#include "validation.hpp"

namespace tf::dynamics {
namespace {

void validate_channel(const SensorChannelParams& channel, const std::string& name) {
  for (int i = 0; i < 3; ++i) {
    const std::string axis = "[" + std::to_string(i) + "]";
    detail::require_closed(name + ".bias" + axis, channel.bias(i), -1e6, 1e6);
    detail::require_closed(name + ".noise_power_density" + axis, channel.noise_power_density(i), 0.0, 1e6);
  }
}

Eigen::Vector3d std_from_power(const SensorChannelParams& channel, double sample_time_s) {
  return (channel.noise_power_density / sample_time_s).cwiseSqrt();
}

}  // namespace

void SensorParams::validate() const {
  detail::require_open_closed("sample_time_s", sample_time_s, 0.0, 10.0);
  validate_channel(position_ned_m, "position_ned_m");
  validate_channel(velocity_ned_mps, "velocity_ned_mps");
  validate_channel(attitude_body_rad, "attitude_body_rad");
  validate_channel(angular_velocity_body_radps, "angular_velocity_body_radps");
  validate_channel(specific_force_body_mps2, "specific_force_body_mps2");
}

SensorParams SensorParams::thesis_ch4_imu(double sample_time_s) {
  SensorParams p;
  p.sample_time_s = sample_time_s;
  p.specific_force_body_mps2.bias = Eigen::Vector3d(0.0900, -0.0600, 0.3370);
  p.specific_force_body_mps2.noise_power_density = 1.0e-3 * Eigen::Vector3d(0.2183, 0.1864, 0.3725);
  p.angular_velocity_body_radps.bias = Eigen::Vector3d(-0.0095, -0.0075, 0.0015);
  p.angular_velocity_body_radps.noise_power_density = Eigen::Vector3d::Zero();
  return p;
}

double GaussianSampler::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Two uniforms from the top 53 bits: u1 in (0, 1] (log-safe), u2 in [0, 1).
  constexpr double kTwoPow53Inv = 1.0 / 9007199254740992.0;
  const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * kTwoPow53Inv;
  const double u2 = static_cast<double>(engine_() >> 11) * kTwoPow53Inv;
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

SensorModel::SensorModel(const SensorParams& params, std::uint64_t seed)
    : params_(detail::validated(params)),
      gaussian_(seed),
      position_std_(std_from_power(params.position_ned_m, params.sample_time_s)),
      velocity_std_(std_from_power(params.velocity_ned_mps, params.sample_time_s)),
      attitude_std_(std_from_power(params.attitude_body_rad, params.sample_time_s)),
      angular_velocity_std_(std_from_power(params.angular_velocity_body_radps, params.sample_time_s)),
      specific_force_std_(std_from_power(params.specific_force_body_mps2, params.sample_time_s)) {}

Eigen::Vector3d SensorModel::draw(const Eigen::Vector3d& std_dev) {
  // Evaluation order fixed explicitly (function-argument order is unspecified in C++).
  const double nx = gaussian_.next();
  const double ny = gaussian_.next();
  const double nz = gaussian_.next();
  return {std_dev.x() * nx, std_dev.y() * ny, std_dev.z() * nz};
}

SensorMeasurement SensorModel::measure(const RigidBodyState& truth,
                                       const Eigen::Vector3d& true_specific_force_body_mps2) {
  SensorMeasurement m;
  m.state.position_ned_m = truth.position_ned_m + params_.position_ned_m.bias + draw(position_std_);
  m.state.velocity_ned_mps = truth.velocity_ned_mps + params_.velocity_ned_mps.bias + draw(velocity_std_);
  const Eigen::Vector3d attitude_error_rad = params_.attitude_body_rad.bias + draw(attitude_std_);
  m.state.R_ned_from_body = truth.R_ned_from_body * tf::math::so3_exp(attitude_error_rad);
  m.state.angular_velocity_body_radps = truth.angular_velocity_body_radps +
                                        params_.angular_velocity_body_radps.bias +
                                        draw(angular_velocity_std_);
  m.specific_force_body_mps2 =
      true_specific_force_body_mps2 + params_.specific_force_body_mps2.bias + draw(specific_force_std_);
  return m;
}

}  // namespace tf::dynamics
