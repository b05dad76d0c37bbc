#include "tf/estimation/nav_state.hpp"

#include "tf/math/so3.hpp"

namespace tf::estimation {

NavState boxplus(const NavState& x, const ErrorVector& d) {
  NavState y = x;
  y.position_ned_m += d.segment<3>(kIdxP);
  y.velocity_ned_mps += d.segment<3>(kIdxV);
  y.R_ned_from_body = x.R_ned_from_body * math::so3_exp(d.segment<3>(kIdxTheta));
  y.gyro_bias_radps += d.segment<3>(kIdxBg);
  y.accel_bias_mps2 += d.segment<3>(kIdxBa);
  y.barometer_bias_m += d(kIdxBaro);
  return y;
}

ErrorVector boxminus(const NavState& a, const NavState& b) {
  ErrorVector d;
  d.segment<3>(kIdxP) = a.position_ned_m - b.position_ned_m;
  d.segment<3>(kIdxV) = a.velocity_ned_mps - b.velocity_ned_mps;
  d.segment<3>(kIdxTheta) = math::so3_log(b.R_ned_from_body.transpose() * a.R_ned_from_body);
  d.segment<3>(kIdxBg) = a.gyro_bias_radps - b.gyro_bias_radps;
  d.segment<3>(kIdxBa) = a.accel_bias_mps2 - b.accel_bias_mps2;
  d(kIdxBaro) = a.barometer_bias_m - b.barometer_bias_m;
  return d;
}

NavState propagate_nominal(const NavState& x, const sensors::ImuSample& imu, double dt_s, double gravity_mps2) {
  NavState y = x;
  const Eigen::Vector3d w = imu.angular_velocity_body_radps - x.gyro_bias_radps;
  const Eigen::Vector3d a_ned =
      x.R_ned_from_body * (imu.specific_force_body_mps2 - x.accel_bias_mps2) + Eigen::Vector3d(0, 0, gravity_mps2);
  y.position_ned_m = x.position_ned_m + x.velocity_ned_mps * dt_s + 0.5 * dt_s * dt_s * a_ned;
  y.velocity_ned_mps = x.velocity_ned_mps + dt_s * a_ned;
  // Re-projected so rounding never accumulates into a non-rotation.
  y.R_ned_from_body = math::project_to_so3(x.R_ned_from_body * math::so3_exp(w * dt_s));
  return y;
}

ErrorMatrix transition_matrix(const NavState& x, const sensors::ImuSample& imu, double dt_s) {
  const Eigen::Vector3d w_dt = (imu.angular_velocity_body_radps - x.gyro_bias_radps) * dt_s;
  const Eigen::Vector3d f = imu.specific_force_body_mps2 - x.accel_bias_mps2;
  const Eigen::Matrix3d& R = x.R_ned_from_body;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // R exp(dtheta) f = R f - R hat(f) dtheta to first order.
  const Eigen::Matrix3d dv_dtheta = -R * math::hat(f) * dt_s;
  const Eigen::Matrix3d dv_dba = -R * dt_s;
  ErrorMatrix F = ErrorMatrix::Identity();
  F.block<3, 3>(kIdxP, kIdxV) = I * dt_s;
  F.block<3, 3>(kIdxP, kIdxTheta) = 0.5 * dt_s * dv_dtheta;
  F.block<3, 3>(kIdxP, kIdxBa) = 0.5 * dt_s * dv_dba;
  F.block<3, 3>(kIdxV, kIdxTheta) = dv_dtheta;
  F.block<3, 3>(kIdxV, kIdxBa) = dv_dba;
  // exp(dtheta) exp(w dt - db_g dt) = exp(w dt) exp(Exp(w dt)^T dtheta - J_r(w dt) db_g dt).
  F.block<3, 3>(kIdxTheta, kIdxTheta) = math::so3_exp(w_dt).transpose();
  F.block<3, 3>(kIdxTheta, kIdxBg) = -math::so3_right_jacobian(w_dt) * dt_s;
  return F;
}

ErrorMatrix discrete_process_noise(const ProcessNoise& n, double dt_s) {
  const double qa = n.accel_noise_density_mps2_per_sqrt_hz * n.accel_noise_density_mps2_per_sqrt_hz;
  const double qg = n.gyro_noise_density_radps_per_sqrt_hz * n.gyro_noise_density_radps_per_sqrt_hz;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  ErrorMatrix Q = ErrorMatrix::Zero();
  Q.block<3, 3>(kIdxP, kIdxP) = qa * dt_s * dt_s * dt_s / 4.0 * I;
  Q.block<3, 3>(kIdxP, kIdxV) = qa * dt_s * dt_s / 2.0 * I;
  Q.block<3, 3>(kIdxV, kIdxP) = qa * dt_s * dt_s / 2.0 * I;
  Q.block<3, 3>(kIdxV, kIdxV) = qa * dt_s * I;
  Q.block<3, 3>(kIdxTheta, kIdxTheta) = qg * dt_s * I;
  const double rg = n.gyro_bias_random_walk_radps_per_sqrt_s;
  const double ra = n.accel_bias_random_walk_mps2_per_sqrt_s;
  const double rb = n.barometer_bias_random_walk_m_per_sqrt_s;
  Q.block<3, 3>(kIdxBg, kIdxBg) = rg * rg * dt_s * I;
  Q.block<3, 3>(kIdxBa, kIdxBa) = ra * ra * dt_s * I;
  Q(kIdxBaro, kIdxBaro) = rb * rb * dt_s;
  return Q;
}

}  // namespace tf::estimation
