#pragma once
// Classical fourth-order Runge-Kutta-Munthe-Kaas (RKMK4) step on SO(3) x R^9 for the
// state of (2.1).
//
// The attitude is written R(t0 + s) = R0 exp(hat(theta(s))), so R' = R hat(w) becomes the
// vector ODE theta' = dexp^-1_theta(w) = J_r(theta)^-1 w in the Lie algebra, which the
// RK4 tableau integrates together with p, v and w; the new attitude is R0 exp(theta(h)).
// Every stage attitude is an exact rotation, so the method stays on SO(3) by
// construction (Munthe-Kaas 1998; Iserles et al. 2000, "Lie-group methods").
//
// dexp^-1 is truncated after the ad^2 term, J_r^-1 w ~ w + 1/2 theta x w + 1/12 theta x
// (theta x w): RKMK of order p needs the series only up to ad^(p-2), because theta = O(h).
//
// After the step, one Newton-Schulz polar iteration R <- R (3I - R^T R)/2 removes the
// O(1e-16) round-off that the product R0 exp(theta) leaves; it moves R by the size of
// that round-off only, so the order stays 4 while |R^T R - I| stays at machine precision
// over arbitrarily long runs.
#include <Eigen/Core>

#include "tf/dynamics/rigid_body.hpp"
#include "tf/dynamics/types.hpp"
#include "tf/math/so3.hpp"

namespace tf::dynamics {

/// The three distinct time nodes of the RK4 tableau; a time-varying input (rotor speeds)
/// is evaluated once per node and reused by the two midpoint stages.
enum class Rk4Node { kStart, kMid, kEnd };

/// theta' = J_r(theta)^-1 w, truncated after the second-order term (see above).
inline Eigen::Vector3d dexp_inverse_truncated(const Eigen::Vector3d& theta_rad,
                                              const Eigen::Vector3d& w_radps) {
  const Eigen::Vector3d theta_cross_w = theta_rad.cross(w_radps);
  return w_radps + 0.5 * theta_cross_w + (1.0 / 12.0) * theta_rad.cross(theta_cross_w);
}

/// One Newton-Schulz step towards the nearest rotation; exact rotations are fixed points.
inline Eigen::Matrix3d reorthonormalize(const Eigen::Matrix3d& R) {
  return 0.5 * R * (3.0 * Eigen::Matrix3d::Identity() - R.transpose() * R);
}

namespace detail {
inline RigidBodyState rkmk4_stage(const RigidBodyState& x0, double a_h, const StateDerivative& k,
                                  const Eigen::Vector3d& theta_rad) {
  RigidBodyState x;
  x.position_ned_m = x0.position_ned_m + a_h * k.position_rate_ned_mps;
  x.velocity_ned_mps = x0.velocity_ned_mps + a_h * k.acceleration_ned_mps2;
  x.R_ned_from_body = x0.R_ned_from_body * tf::math::so3_exp(theta_rad);
  x.angular_velocity_body_radps = x0.angular_velocity_body_radps + a_h * k.angular_acceleration_body_radps2;
  return x;
}
}  // namespace detail

/// One RKMK4 step of length h_s. `derivative(Rk4Node node, double offset_s, const
/// RigidBodyState& x)` returns the StateDerivative at time t0 + offset_s (offset_s is 0,
/// h/2 or h, matching node).
template <class Derivative>
RigidBodyState rkmk4_step(const RigidBodyState& x0, double h_s, Derivative&& derivative) {
  const double half_h = 0.5 * h_s;

  const StateDerivative k1 = derivative(Rk4Node::kStart, 0.0, x0);
  const Eigen::Vector3d theta_rate1 = k1.attitude_rate_body_radps;  // dexp^-1_0 = identity

  const Eigen::Vector3d theta2 = half_h * theta_rate1;
  const StateDerivative k2 = derivative(Rk4Node::kMid, half_h, detail::rkmk4_stage(x0, half_h, k1, theta2));
  const Eigen::Vector3d theta_rate2 = dexp_inverse_truncated(theta2, k2.attitude_rate_body_radps);

  const Eigen::Vector3d theta3 = half_h * theta_rate2;
  const StateDerivative k3 = derivative(Rk4Node::kMid, half_h, detail::rkmk4_stage(x0, half_h, k2, theta3));
  const Eigen::Vector3d theta_rate3 = dexp_inverse_truncated(theta3, k3.attitude_rate_body_radps);

  const Eigen::Vector3d theta4 = h_s * theta_rate3;
  const StateDerivative k4 = derivative(Rk4Node::kEnd, h_s, detail::rkmk4_stage(x0, h_s, k3, theta4));
  const Eigen::Vector3d theta_rate4 = dexp_inverse_truncated(theta4, k4.attitude_rate_body_radps);

  const double w = h_s / 6.0;
  RigidBodyState x1;
  x1.position_ned_m = x0.position_ned_m + w * (k1.position_rate_ned_mps + 2.0 * k2.position_rate_ned_mps +
                                               2.0 * k3.position_rate_ned_mps + k4.position_rate_ned_mps);
  x1.velocity_ned_mps = x0.velocity_ned_mps + w * (k1.acceleration_ned_mps2 + 2.0 * k2.acceleration_ned_mps2 +
                                                   2.0 * k3.acceleration_ned_mps2 + k4.acceleration_ned_mps2);
  x1.angular_velocity_body_radps =
      x0.angular_velocity_body_radps +
      w * (k1.angular_acceleration_body_radps2 + 2.0 * k2.angular_acceleration_body_radps2 +
           2.0 * k3.angular_acceleration_body_radps2 + k4.angular_acceleration_body_radps2);
  const Eigen::Vector3d theta = w * (theta_rate1 + 2.0 * theta_rate2 + 2.0 * theta_rate3 + theta_rate4);
  x1.R_ned_from_body = reorthonormalize(x0.R_ned_from_body * tf::math::so3_exp(theta));
  return x1;
}

}  // namespace tf::dynamics
