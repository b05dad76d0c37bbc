#include <cmath>
#include <string>

#include "tf/params/checks.hpp"
#include "tf/sensors/sensor_params.hpp"

namespace tf::sensors {
namespace {

using params::require_closed;
using params::require_open_closed;

void require_rate_divides_imu(std::string_view field, double rate_hz, double imu_rate_hz) {
  require_open_closed(field, rate_hz, 0.0, imu_rate_hz);
  const double ratio = imu_rate_hz / rate_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    params::fail_range(field, "a rate that divides the IMU rate " + std::to_string(imu_rate_hz) + " Hz", rate_hz);
  }
}

void require_std(std::string_view field, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) require_closed(std::string(field) + "[" + std::to_string(i) + "]", v(i), 0.0, 1e3);
}

}  // namespace

long ticks_per_sample(double imu_rate_hz, double rate_hz) { return std::lround(imu_rate_hz / rate_hz); }

void ImuParams::validate() const {
  require_closed("imu.sample_rate_hz", sample_rate_hz, 10.0, 1e5);
  require_closed("imu.gyro_noise_density_radps_per_sqrt_hz", gyro_noise_density_radps_per_sqrt_hz, 0.0, 1.0);
  require_closed("imu.gyro_bias_random_walk_radps_per_sqrt_s", gyro_bias_random_walk_radps_per_sqrt_s, 0.0, 1.0);
  require_closed("imu.gyro_turn_on_bias_std_radps", gyro_turn_on_bias_std_radps, 0.0, 1.0);
  require_closed("imu.accel_noise_density_mps2_per_sqrt_hz", accel_noise_density_mps2_per_sqrt_hz, 0.0, 10.0);
  require_closed("imu.accel_bias_random_walk_mps2_per_sqrt_s", accel_bias_random_walk_mps2_per_sqrt_s, 0.0, 10.0);
  require_closed("imu.accel_turn_on_bias_std_mps2", accel_turn_on_bias_std_mps2, 0.0, 10.0);
}

void PositionSourceParams::validate(double imu_rate_hz) const {
  require_rate_divides_imu("position.rate_hz", rate_hz, imu_rate_hz);
  require_closed("position.latency_s", latency_s, 0.0, 1.0);
  require_std("position.position_noise_std_m", position_noise_std_m);
  require_std("position.velocity_noise_std_mps", velocity_noise_std_mps);
  // A filter cannot weigh an exact measurement: every provided axis needs some noise.
  for (int i = 0; i < 3; ++i) {
    params::require_positive("position.position_noise_std_m[" + std::to_string(i) + "]", position_noise_std_m(i));
    if (provides_velocity) {
      params::require_positive("position.velocity_noise_std_mps[" + std::to_string(i) + "]",
                               velocity_noise_std_mps(i));
    }
  }
  for (std::size_t i = 0; i < dropouts.size(); ++i) {
    const std::string at = "position.dropouts[" + std::to_string(i) + "]";
    require_closed(at + ".from_s", dropouts[i].from_s, 0.0, 1e6);
    require_closed(at + ".to_s", dropouts[i].to_s, dropouts[i].from_s, 1e6);
  }
}

void BarometerParams::validate(double imu_rate_hz) const {
  require_rate_divides_imu("barometer.rate_hz", rate_hz, imu_rate_hz);
  require_open_closed("barometer.noise_std_m", noise_std_m, 0.0, 100.0);
  require_closed("barometer.bias_random_walk_m_per_sqrt_s", bias_random_walk_m_per_sqrt_s, 0.0, 10.0);
  require_closed("barometer.turn_on_bias_std_m", turn_on_bias_std_m, 0.0, 1e3);
}

void YawSourceParams::validate(double imu_rate_hz) const {
  require_rate_divides_imu("yaw.rate_hz", rate_hz, imu_rate_hz);
  require_open_closed("yaw.noise_std_rad", noise_std_rad, 0.0, 1.0);
}

void SensorSuiteParams::validate() const {
  imu.validate();
  if (has_position) position.validate(imu.sample_rate_hz);
  if (has_barometer) barometer.validate(imu.sample_rate_hz);
  if (has_yaw) yaw.validate(imu.sample_rate_hz);
}

}  // namespace tf::sensors
