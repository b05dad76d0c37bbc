#pragma once
// Parameters of the sensors a real vehicle flies on, in datasheet units.
//
// Noise conventions (the ones datasheets and Allan-variance tools use):
//   white noise density N [unit/sqrt(Hz)] sampled at f_s gives per-sample
//     std = N sqrt(f_s);
//   a bias random walk K [unit/sqrt(s)] grows the bias between samples by
//     std = K sqrt(1 / f_s).
// A "turn-on bias" is the constant offset left after power-up calibration, drawn once
// per run from N(0, std^2) per axis.
//
// Every rate must divide the IMU rate: all sensors sample on IMU ticks, so one integer
// clock orders every measurement and the filter's delayed updates replay exactly.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "tf/params/fields.hpp"

namespace tf::sensors {

struct ImuParams {
  double sample_rate_hz = 1000.0;
  double gyro_noise_density_radps_per_sqrt_hz = 0.0;
  double gyro_bias_random_walk_radps_per_sqrt_s = 0.0;
  double gyro_turn_on_bias_std_radps = 0.0;
  double accel_noise_density_mps2_per_sqrt_hz = 0.0;
  double accel_bias_random_walk_mps2_per_sqrt_s = 0.0;
  double accel_turn_on_bias_std_mps2 = 0.0;

  double period_s() const { return 1.0 / sample_rate_hz; }
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// A time window without fixes (GNSS outage, motion-capture occlusion), s since start.
struct Dropout {
  double from_s = 0.0;
  double to_s = 0.0;
};

/// A position source: GNSS (RTK) or motion capture. Fixes are sampled every 1/rate_hz
/// and reach the estimator latency_s later.
struct PositionSourceParams {
  double rate_hz = 10.0;
  double latency_s = 0.0;
  /// Per-fix white noise, NED axes, m.
  Eigen::Vector3d position_noise_std_m = Eigen::Vector3d::Zero();
  /// GNSS receivers also report velocity (Doppler); motion capture does not.
  bool provides_velocity = false;
  Eigen::Vector3d velocity_noise_std_mps = Eigen::Vector3d::Zero();
  std::vector<Dropout> dropouts;

  void validate(double imu_rate_hz) const;
};

/// Barometric height (up positive) above an unknown reference: -p_z + offset, where the
/// offset starts at a turn-on value and drifts as a random walk.
struct BarometerParams {
  double rate_hz = 50.0;
  double noise_std_m = 0.0;
  double bias_random_walk_m_per_sqrt_s = 0.0;
  double turn_on_bias_std_m = 0.0;

  void validate(double imu_rate_hz) const;
};

/// A heading source (calibrated magnetometer, dual-antenna GNSS): yaw of the ZYX Euler
/// angles, rad.
struct YawSourceParams {
  double rate_hz = 50.0;
  double noise_std_rad = 0.0;

  void validate(double imu_rate_hz) const;
};

/// The scenario keys of each sensor (`sensor_suite.imu: {...}` etc.). validate() also
/// checks that every rate divides the IMU rate, that every provided velocity axis has
/// noise, and the dropouts.
inline constexpr params::Field<ImuParams> kImuFields[] = {
    {"sample_rate_hz", "Hz", &ImuParams::sample_rate_hz, params::closed(10.0, 1e5), "IMU sample rate (the tick)"},
    {"gyro_noise_density_radps_per_sqrt_hz", "rad/s/sqrt(Hz)", &ImuParams::gyro_noise_density_radps_per_sqrt_hz,
     params::closed(0.0, 1.0), "gyro white noise density"},
    {"gyro_bias_random_walk_radps_per_sqrt_s", "rad/s/sqrt(s)", &ImuParams::gyro_bias_random_walk_radps_per_sqrt_s,
     params::closed(0.0, 1.0), "gyro bias random walk"},
    {"gyro_turn_on_bias_std_radps", "rad/s", &ImuParams::gyro_turn_on_bias_std_radps, params::closed(0.0, 1.0),
     "gyro turn-on bias, 1 sigma per axis"},
    {"accel_noise_density_mps2_per_sqrt_hz", "m/s^2/sqrt(Hz)", &ImuParams::accel_noise_density_mps2_per_sqrt_hz,
     params::closed(0.0, 10.0), "accelerometer white noise density"},
    {"accel_bias_random_walk_mps2_per_sqrt_s", "m/s^2/sqrt(s)", &ImuParams::accel_bias_random_walk_mps2_per_sqrt_s,
     params::closed(0.0, 10.0), "accelerometer bias random walk"},
    {"accel_turn_on_bias_std_mps2", "m/s^2", &ImuParams::accel_turn_on_bias_std_mps2, params::closed(0.0, 10.0),
     "accelerometer turn-on bias, 1 sigma per axis"},
};
inline constexpr params::Field<PositionSourceParams> kPositionSourceFields[] = {
    {"rate_hz", "Hz", &PositionSourceParams::rate_hz, params::closed(1e-3, 1e5), "fix rate (divides the IMU rate)"},
    {"latency_s", "s", &PositionSourceParams::latency_s, params::closed(0.0, 1.0),
     "delay from sampling to the estimator"},
    {"position_noise_std_m", "m", &PositionSourceParams::position_noise_std_m, params::open_closed(0.0, 1e3),
     "per-fix white noise, NED axes"},
    {"provides_velocity", "", &PositionSourceParams::provides_velocity, {}, "fixes carry velocity (GNSS Doppler)"},
    {"velocity_noise_std_mps", "m/s", &PositionSourceParams::velocity_noise_std_mps, params::closed(0.0, 1e3),
     "per-fix velocity white noise (> 0 when provides_velocity)"},
};
inline constexpr params::Field<BarometerParams> kBarometerFields[] = {
    {"rate_hz", "Hz", &BarometerParams::rate_hz, params::closed(1e-3, 1e5), "sample rate (divides the IMU rate)"},
    {"noise_std_m", "m", &BarometerParams::noise_std_m, params::open_closed(0.0, 100.0), "white noise"},
    {"bias_random_walk_m_per_sqrt_s", "m/sqrt(s)", &BarometerParams::bias_random_walk_m_per_sqrt_s,
     params::closed(0.0, 10.0), "offset random walk"},
    {"turn_on_bias_std_m", "m", &BarometerParams::turn_on_bias_std_m, params::closed(0.0, 1e3),
     "turn-on offset, 1 sigma"},
};
inline constexpr params::Field<YawSourceParams> kYawSourceFields[] = {
    {"rate_hz", "Hz", &YawSourceParams::rate_hz, params::closed(1e-3, 1e5), "sample rate (divides the IMU rate)"},
    {"noise_std_rad", "rad", &YawSourceParams::noise_std_rad, params::open_closed(0.0, 1.0), "white noise"},
};

struct SensorSuiteParams {
  ImuParams imu;
  bool has_position = false;
  PositionSourceParams position;
  bool has_barometer = false;
  BarometerParams barometer;
  bool has_yaw = false;
  YawSourceParams yaw;

  void validate() const;
};

/// Named presets. ICM-42688-P noise densities are its datasheet's; the bias random walks
/// and post-calibration turn-on biases are not on that datasheet and are typical MEMS
/// values, stated here so nobody mistakes them for the vendor's.
ImuParams icm42688_imu();
/// Multi-band RTK GNSS (u-blox ZED-F9P class): 1 cm horizontal, 2 cm vertical, 10 Hz,
/// 50 ms latency, Doppler velocity 3 / 5 cm/s.
PositionSourceParams rtk_gnss_position();
/// Optical motion capture: 0.5 mm, 100 Hz, 10 ms latency, no velocity.
PositionSourceParams motion_capture_position();
/// BMP388-class barometer in prop wash: 5 cm per sample at 50 Hz, slow drift.
BarometerParams bmp388_barometer();
/// Calibrated magnetometer heading: 0.5 deg per sample at 50 Hz.
YawSourceParams magnetometer_yaw();
/// Every source, each its preset above (ICM-42688 IMU, RTK GNSS, BMP388, magnetometer):
/// the suite of the shipped *-sensors scenarios.
SensorSuiteParams outdoor_rtk_suite();

/// The preset names the scenario loader accepts for each sensor.
const std::vector<std::string>& imu_preset_names();
const std::vector<std::string>& position_preset_names();
const std::vector<std::string>& barometer_preset_names();
const std::vector<std::string>& yaw_preset_names();
ImuParams imu_preset(const std::string& name);
PositionSourceParams position_preset(const std::string& name);
BarometerParams barometer_preset(const std::string& name);
YawSourceParams yaw_preset(const std::string& name);

/// The number of IMU ticks between samples of a sensor at rate_hz (validate() checks it
/// is an integer).
long ticks_per_sample(double imu_rate_hz, double rate_hz);

}  // namespace tf::sensors
