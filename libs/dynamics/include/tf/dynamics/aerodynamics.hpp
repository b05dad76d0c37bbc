#pragma once
// Drag models, all driven by the air-relative velocity v_air = v - v_wind
// (DisturbanceInput::wind_velocity_ned_mps), expressed in the body frame.
//
// - Rotor drag (linear): blade flapping and induced drag tilt each rotor's force against
//   the in-plane air velocity, proportionally to the rotor speed (e.g. Kai et al. 2017,
//   Faessler et al. 2018): f = -k_r * sum_i(omega_i) * (v_air,x, v_air,y, 0)_body.
// - Body drag (quadratic): parasitic drag of the frame, f_i = -k_i |v_air| v_air,i per
//   body axis with k_i = 1/2 rho C_D,i A_i.
// - Rotational damping (linear): tau = -k_w w.
// The thesis lumps everything else into f_a, tau_a (2.1).
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include "tf/dynamics/types.hpp"

namespace tf::dynamics {

inline Eigen::Vector3d rotor_drag_force_body_N(double coefficient_N_per_mps_per_radps,
                                               double rotor_speed_sum_radps,
                                               const Eigen::Vector3d& air_velocity_body_mps) {
  const double k = coefficient_N_per_mps_per_radps * rotor_speed_sum_radps;
  return {-k * air_velocity_body_mps.x(), -k * air_velocity_body_mps.y(), 0.0};
}

inline Eigen::Vector3d body_drag_force_body_N(const Eigen::Vector3d& coefficients_N_per_mps2,
                                              const Eigen::Vector3d& air_velocity_body_mps) {
  return -air_velocity_body_mps.norm() * coefficients_N_per_mps2.cwiseProduct(air_velocity_body_mps);
}

inline Eigen::Vector3d angular_drag_torque_body_Nm(double coefficient_Nm_per_radps,
                                                   const Eigen::Vector3d& angular_velocity_body_radps) {
  return -coefficient_Nm_per_radps * angular_velocity_body_radps;
}

}  // namespace tf::dynamics
