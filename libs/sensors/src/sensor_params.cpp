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

}  // namespace

long ticks_per_sample(double imu_rate_hz, double rate_hz) { return std::lround(imu_rate_hz / rate_hz); }

void ImuParams::validate() const { params::check_fields<ImuParams>(*this, kImuFields, "imu."); }

void PositionSourceParams::validate(double imu_rate_hz) const {
  params::check_fields<PositionSourceParams>(*this, kPositionSourceFields, "position.");
  require_rate_divides_imu("position.rate_hz", rate_hz, imu_rate_hz);
  // A filter cannot weigh an exact measurement: every provided axis needs some noise.
  if (provides_velocity) {
    for (int i = 0; i < 3; ++i) {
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
  params::check_fields<BarometerParams>(*this, kBarometerFields, "barometer.");
  require_rate_divides_imu("barometer.rate_hz", rate_hz, imu_rate_hz);
}

void YawSourceParams::validate(double imu_rate_hz) const {
  params::check_fields<YawSourceParams>(*this, kYawSourceFields, "yaw.");
  require_rate_divides_imu("yaw.rate_hz", rate_hz, imu_rate_hz);
}

void SensorSuiteParams::validate() const {
  imu.validate();
  if (has_position) position.validate(imu.sample_rate_hz);
  if (has_barometer) barometer.validate(imu.sample_rate_hz);
  if (has_yaw) yaw.validate(imu.sample_rate_hz);
}

}  // namespace tf::sensors
