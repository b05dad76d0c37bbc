#include <numbers>
#include <stdexcept>

#include "tf/sensors/sensor_params.hpp"

namespace tf::sensors {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kStandardGravity_mps2 = 9.80665;

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

[[noreturn]] void unknown(const std::string& what, const std::string& name, const std::vector<std::string>& names) {
  throw std::invalid_argument(what + ": expected one of " + joined(names) + ", got '" + name + "'");
}

}  // namespace

ImuParams icm42688_imu() {
  ImuParams p;
  p.sample_rate_hz = 1000.0;
  // Datasheet (ICM-42688-P DS-000347): gyro rate noise 0.0028 deg/s/sqrt(Hz), accel
  // noise 70 ug/sqrt(Hz).
  p.gyro_noise_density_radps_per_sqrt_hz = 0.0028 * kDegToRad;
  p.accel_noise_density_mps2_per_sqrt_hz = 70e-6 * kStandardGravity_mps2;
  // Not on the datasheet; typical consumer-MEMS Allan figures (bias instability of a few
  // deg/h and tens of ug) expressed as random walks.
  p.gyro_bias_random_walk_radps_per_sqrt_s = 2.0e-5;
  p.accel_bias_random_walk_mps2_per_sqrt_s = 2.0e-4;
  // Residual offsets after a power-up calibration (the raw zero-rate offset of +-0.5 deg/s
  // and +-20 mg is removed at start-up, as every autopilot does).
  p.gyro_turn_on_bias_std_radps = 0.1 * kDegToRad;
  p.accel_turn_on_bias_std_mps2 = 0.05;
  return p;
}

PositionSourceParams rtk_gnss_position() {
  PositionSourceParams p;
  p.rate_hz = 10.0;
  p.latency_s = 0.05;
  p.position_noise_std_m = Eigen::Vector3d(0.01, 0.01, 0.02);
  p.provides_velocity = true;
  p.velocity_noise_std_mps = Eigen::Vector3d(0.03, 0.03, 0.05);
  return p;
}

PositionSourceParams motion_capture_position() {
  PositionSourceParams p;
  p.rate_hz = 100.0;
  p.latency_s = 0.01;
  p.position_noise_std_m = Eigen::Vector3d::Constant(0.0005);
  p.provides_velocity = false;
  return p;
}

BarometerParams bmp388_barometer() {
  BarometerParams p;
  p.rate_hz = 50.0;
  p.noise_std_m = 0.05;
  p.bias_random_walk_m_per_sqrt_s = 0.005;
  p.turn_on_bias_std_m = 0.5;
  return p;
}

YawSourceParams magnetometer_yaw() {
  YawSourceParams p;
  p.rate_hz = 50.0;
  p.noise_std_rad = 0.5 * kDegToRad;
  return p;
}

SensorSuiteParams outdoor_rtk_suite() {
  SensorSuiteParams p;
  p.imu = icm42688_imu();
  p.has_position = true;
  p.position = rtk_gnss_position();
  p.has_barometer = true;
  p.barometer = bmp388_barometer();
  p.has_yaw = true;
  p.yaw = magnetometer_yaw();
  return p;
}

const std::vector<std::string>& imu_preset_names() {
  static const std::vector<std::string> names{"icm42688"};
  return names;
}
const std::vector<std::string>& position_preset_names() {
  static const std::vector<std::string> names{"rtk_gnss", "motion_capture"};
  return names;
}
const std::vector<std::string>& barometer_preset_names() {
  static const std::vector<std::string> names{"bmp388"};
  return names;
}
const std::vector<std::string>& yaw_preset_names() {
  static const std::vector<std::string> names{"magnetometer"};
  return names;
}

ImuParams imu_preset(const std::string& name) {
  if (name == "icm42688") return icm42688_imu();
  unknown("imu preset", name, imu_preset_names());
}
PositionSourceParams position_preset(const std::string& name) {
  if (name == "rtk_gnss") return rtk_gnss_position();
  if (name == "motion_capture") return motion_capture_position();
  unknown("position preset", name, position_preset_names());
}
BarometerParams barometer_preset(const std::string& name) {
  if (name == "bmp388") return bmp388_barometer();
  unknown("barometer preset", name, barometer_preset_names());
}
YawSourceParams yaw_preset(const std::string& name) {
  if (name == "magnetometer") return magnetometer_yaw();
  unknown("yaw preset", name, yaw_preset_names());
}

}  // namespace tf::sensors
