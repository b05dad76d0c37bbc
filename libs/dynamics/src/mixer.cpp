#include "tf/dynamics/mixer.hpp"

#include <algorithm>
#include <cmath>

#include "validation.hpp"

namespace tf::dynamics {

Mixer::Mixer(double thrust_coefficient_N_per_radps2, double torque_coefficient_Nm_per_radps2,
             double moment_arm_m)
    : c_T_(thrust_coefficient_N_per_radps2),
      c_Q_(torque_coefficient_Nm_per_radps2),
      l_(moment_arm_m),
      c_T_l_(thrust_coefficient_N_per_radps2 * moment_arm_m) {
  detail::require_open_closed("thrust_coefficient_N_per_radps2", c_T_, 0.0, 1.0);
  detail::require_open_closed("torque_coefficient_Nm_per_radps2", c_Q_, 0.0, 1.0);
  detail::require_open_closed("moment_arm_m", l_, 0.0, 10.0);
}

RotorSpeedsSquared Mixer::speeds_squared(const ThrustTorque& wrench) const {
  // M^-1 = M^T diag(1/|row_k|^2) because the rows of M are orthogonal; |row_k|^2 = 4 a_k^2.
  const double thrust_term = wrench.thrust_N / (4.0 * c_T_);
  const double roll_term = wrench.torque_body_Nm.x() / (4.0 * c_T_l_);
  const double pitch_term = wrench.torque_body_Nm.y() / (4.0 * c_T_l_);
  const double yaw_term = wrench.torque_body_Nm.z() / (4.0 * c_Q_);
  RotorSpeedsSquared w2;
  for (std::size_t i = 0; i < 4; ++i) {
    w2[i] = thrust_term + kRollSign[i] * roll_term + kPitchSign[i] * pitch_term + kYawSign[i] * yaw_term;
  }
  return w2;
}

RotorSpeeds Mixer::rotor_speeds(const ThrustTorque& wrench, double min_speed_radps,
                                double max_speed_radps) const {
  const RotorSpeedsSquared w2 = speeds_squared(wrench);
  RotorSpeeds speeds;
  for (std::size_t i = 0; i < 4; ++i) {
    speeds[i] = std::clamp(std::sqrt(std::max(w2[i], 0.0)), min_speed_radps, max_speed_radps);
  }
  return speeds;
}

Eigen::Matrix4d Mixer::matrix() const {
  Eigen::Matrix4d M;
  for (int i = 0; i < 4; ++i) {
    const auto k = static_cast<std::size_t>(i);
    M(0, i) = c_T_;
    M(1, i) = kRollSign[k] * c_T_l_;
    M(2, i) = kPitchSign[k] * c_T_l_;
    M(3, i) = kYawSign[k] * c_Q_;
  }
  return M;
}

Eigen::Matrix4d Mixer::inverse_matrix() const {
  const Eigen::Vector4d inv_row_norm2(1.0 / (4.0 * c_T_ * c_T_), 1.0 / (4.0 * c_T_l_ * c_T_l_),
                                      1.0 / (4.0 * c_T_l_ * c_T_l_), 1.0 / (4.0 * c_Q_ * c_Q_));
  return matrix().transpose() * inv_row_norm2.asDiagonal();
}

RotorSpeeds hover_rotor_speeds(const VehicleParams& vehicle, double mass_kg) {
  const double w =
      std::sqrt(mass_kg * vehicle.gravity_mps2 / (4.0 * vehicle.rotor.thrust_coefficient_N_per_radps2));
  return {w, w, w, w};
}

}  // namespace tf::dynamics
