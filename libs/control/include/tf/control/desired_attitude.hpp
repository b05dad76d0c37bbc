#pragma once
// Desired attitude from a thrust vector and a heading, with its angular velocity and
// acceleration (differential flatness, thesis 4.5 start and (5.9), after Mellinger &
// Kumar [105]):
//   z_d = -F / |F|                          (thrust acts along body -z in NED)
//   y_c = [-sin psi, cos psi, 0]
//   x_d = (y_c x z_d) / |y_c x z_d|,   y_d = z_d x x_d,   R_d = [x_d y_d z_d].
// The thesis writes z_B,des = f/|f| (4.8) with the sign folded into f; with our
// convention (force = -T R e3) the body z-axis is opposite to the force.
//
// Derivatives: given F, F', F'' and psi, psi', psi'', every column is differentiated
// twice in closed form (derivative of a normalised vector, of a cross product), then
//   w_d = vee(R_d^T R_d'),   w_d' = vee(R_d^T R_d'')    (R^T R'' = hat(w)^2 + hat(w')),
// both expressed in the desired frame D.
//
// Singular cases: |F| ~ 0 (free fall: no thrust direction) keeps `fallback_body_z_ned`
// with zero rates and sets `degenerate`; z_d parallel to y_c (90 deg roll towards the
// heading's side) switches to x_c = [cos psi, sin psi, 0]: y_d = (z_d x x_c)/|.|,
// x_d = y_d x z_d, which is continuous with the main branch wherever both are defined
// up to the heading ambiguity that is unavoidable there.
#include <Eigen/Core>

namespace tf::control {

/// Thrust force vector (NED) and its first two time derivatives.
struct ThrustVectorDerivatives {
  Eigen::Vector3d force_ned_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_rate_ned_Nps = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_acceleration_ned_Nps2 = Eigen::Vector3d::Zero();
};

struct DesiredAttitude {
  Eigen::Matrix3d R_ned_from_desired = Eigen::Matrix3d::Identity();
  Eigen::Vector3d angular_velocity_desired_radps = Eigen::Vector3d::Zero();       ///< in D
  Eigen::Vector3d angular_acceleration_desired_radps2 = Eigen::Vector3d::Zero();  ///< in D
  bool degenerate = false;  ///< |F| below min_force_N: fallback axis used
};

/// See the file comment. min_force_N (> 0) is the |F| below which the direction is
/// considered undefined.
DesiredAttitude desired_attitude_from_thrust(const ThrustVectorDerivatives& thrust, double yaw_rad,
                                             double yaw_rate_radps, double yaw_acceleration_radps2,
                                             const Eigen::Vector3d& fallback_body_z_ned,
                                             double min_force_N = 1e-6);

}  // namespace tf::control
