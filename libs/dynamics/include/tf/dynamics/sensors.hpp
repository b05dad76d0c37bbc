#pragma once
// Measured state = truth + constant bias + white noise, per axis, seeded.
//
// Noise is specified as the height P of the (two-sided) power spectral density of
// continuous white noise, in unit^2/Hz ("noise power", as in the thesis Ch. 4 footnote
// and Simulink's Band-Limited White Noise block). Sampling it every Ts seconds gives
// independent Gaussian samples with
//     variance = P / Ts,   std = sqrt(P / Ts)
// (the zero-order-hold discretisation that block uses). Example: the thesis accel x axis
// P = 0.2183e-3 (m/s^2)^2/Hz at Ts = 0.005 s gives std = 0.209 m/s^2.
//
// Channels: position (NED, m), velocity (NED, m/s), attitude (rotation vector in the
// body frame, rad: R_meas = R exp(hat(bias + noise))), body rates (gyro, rad/s) and
// specific force (accelerometer, body frame, m/s^2).
//
// Randomness: std::mt19937_64 with the caller's seed, turned into Gaussians by our own
// Box-Muller transform (std::normal_distribution is not specified bit-for-bit across
// standard libraries). Every sample draws all 15 numbers in a fixed order (channel by
// channel, x y z), also for noiseless channels, so streams stay aligned when one
// channel's noise is switched off.
#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "tf/dynamics/types.hpp"

namespace tf::dynamics {

struct SensorChannelParams {
  /// Constant offset added to the truth, unit of the channel.
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  /// White-noise PSD height per axis, unit^2/Hz (>= 0).
  Eigen::Vector3d noise_power_density = Eigen::Vector3d::Zero();
};

struct SensorParams {
  /// Time between samples; sets std = sqrt(P / Ts), s.
  double sample_time_s = 0.01;
  SensorChannelParams position_ned_m;
  SensorChannelParams velocity_ned_mps;
  SensorChannelParams attitude_body_rad;
  SensorChannelParams angular_velocity_body_radps;
  SensorChannelParams specific_force_body_mps2;

  /// Throws std::invalid_argument naming the field (Ts in (0, 10] s; biases finite;
  /// densities finite and >= 0).
  void validate() const;

  /// Thesis Ch. 4 IMU (footnote 3 of 4.6.4, the Simulink Parrot model): accel bias
  /// [0.09, -0.06, 0.337] m/s^2, gyro bias [-0.0095, -0.0075, 0.0015] rad/s, accel noise
  /// power 1e-3 [0.2183, 0.1864, 0.3725] (m/s^2)^2/Hz, gyro noise power 0. Position,
  /// velocity and attitude are exact (the thesis gives no figures for them).
  static SensorParams thesis_ch4_imu(double sample_time_s);
};

/// Per-sample standard deviation of white noise with PSD height P sampled every Ts.
inline double noise_std_from_power_density(double noise_power_density, double sample_time_s) {
  return std::sqrt(noise_power_density / sample_time_s);
}

struct SensorMeasurement {
  RigidBodyState state;
  Eigen::Vector3d specific_force_body_mps2 = Eigen::Vector3d::Zero();
};

/// Deterministic standard-normal sampler on top of std::mt19937_64.
class GaussianSampler {
 public:
  explicit GaussianSampler(std::uint64_t seed) : engine_(seed) {}
  double next();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

class SensorModel {
 public:
  /// Validates params (std::invalid_argument).
  SensorModel(const SensorParams& params, std::uint64_t seed);

  /// One sample from the true state and the true specific force (Plant::specific_force_body_mps2()).
  SensorMeasurement measure(const RigidBodyState& truth,
                            const Eigen::Vector3d& true_specific_force_body_mps2);

  const SensorParams& params() const { return params_; }
  /// Per-sample noise std of each channel, sqrt(P / Ts).
  const Eigen::Vector3d& position_noise_std_m() const { return position_std_; }
  const Eigen::Vector3d& velocity_noise_std_mps() const { return velocity_std_; }
  const Eigen::Vector3d& attitude_noise_std_rad() const { return attitude_std_; }
  const Eigen::Vector3d& angular_velocity_noise_std_radps() const { return angular_velocity_std_; }
  const Eigen::Vector3d& specific_force_noise_std_mps2() const { return specific_force_std_; }

 private:
  Eigen::Vector3d draw(const Eigen::Vector3d& std_dev);

  SensorParams params_;
  GaussianSampler gaussian_;
  Eigen::Vector3d position_std_;
  Eigen::Vector3d velocity_std_;
  Eigen::Vector3d attitude_std_;
  Eigen::Vector3d angular_velocity_std_;
  Eigen::Vector3d specific_force_std_;
};

}  // namespace tf::dynamics
