#pragma once
// The navigation state of the error-state Kalman filter and its error parametrisation.
//
// Nominal state x = (p_ned, v_ned, R_ned_from_body, b_g, b_a, b_baro). The error
// delta = (dp, dv, dtheta, db_g, db_a, db_baro), 16 numbers, acts as
//   p = p^ + dp, v = v^ + dv, R = R^ exp(hat(dtheta))  (body-frame attitude error),
//   b_g = b_g^ + db_g, b_a = b_a^ + db_a, b_baro = b_baro^ + db_baro.
//
// IMU propagation over one sample dt (gyro w_m, accelerometer f_m, both body frame):
//   w = w_m - b_g, a_ned = R (f_m - b_a) + g e3,
//   p+ = p + v dt + a_ned dt^2 / 2,  v+ = v + a_ned dt,  R+ = R exp(hat(w dt)).
// transition_matrix() is the exact first-order linearisation of that discrete map in
// the error (Sola, "Quaternion kinematics for the error-state Kalman filter", 2017,
// 7.2, with the right Jacobian for the bias term), checked against finite differences
// in tests/estimation.
#include <Eigen/Core>

#include "tf/sensors/measurements.hpp"

namespace tf::estimation {

inline constexpr int kErrorDim = 16;
inline constexpr int kIdxP = 0;
inline constexpr int kIdxV = 3;
inline constexpr int kIdxTheta = 6;
inline constexpr int kIdxBg = 9;
inline constexpr int kIdxBa = 12;
inline constexpr int kIdxBaro = 15;

using ErrorVector = Eigen::Matrix<double, kErrorDim, 1>;
using ErrorMatrix = Eigen::Matrix<double, kErrorDim, kErrorDim>;

struct NavState {
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_ned_from_body = Eigen::Matrix3d::Identity();
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();
  double barometer_bias_m = 0.0;
};

/// x (+) delta.
NavState boxplus(const NavState& x, const ErrorVector& delta);
/// a (-) b: the delta with b (+) delta = a.
ErrorVector boxminus(const NavState& a, const NavState& b);

/// The discrete IMU step above.
NavState propagate_nominal(const NavState& x, const sensors::ImuSample& imu, double dt_s, double gravity_mps2);
/// d(delta+)/d(delta) of propagate_nominal at x.
ErrorMatrix transition_matrix(const NavState& x, const sensors::ImuSample& imu, double dt_s);

/// Continuous noise densities of the error dynamics (libs/sensors units).
struct ProcessNoise {
  double gyro_noise_density_radps_per_sqrt_hz = 0.0;
  double accel_noise_density_mps2_per_sqrt_hz = 0.0;
  double gyro_bias_random_walk_radps_per_sqrt_s = 0.0;
  double accel_bias_random_walk_mps2_per_sqrt_s = 0.0;
  double barometer_bias_random_walk_m_per_sqrt_s = 0.0;
};

/// Covariance added by one step. The sensors hold one noise sample over dt (per-sample
/// std N sqrt(1/dt)), so through the step above the accelerometer noise adds N^2 dt to
/// dv, N^2 dt^3/4 to dp and N^2 dt^2/2 between them; the gyro noise adds N^2 dt to
/// dtheta; the biases walk by K^2 dt. The accelerometer noise is isotropic, so the
/// attitude that rotates it drops out.
ErrorMatrix discrete_process_noise(const ProcessNoise& noise, double dt_s);

}  // namespace tf::estimation
