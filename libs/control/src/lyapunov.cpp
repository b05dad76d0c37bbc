#include "tf/control/lyapunov.hpp"

#include "tf/math/so3.hpp"

namespace tf::control {

double attitude_lyapunov_v5(const AttitudeLyapunovInputs& in) {
  const Eigen::Vector3d& r = in.attitude_error_rad;
  const Eigen::Vector3d& w = in.angular_velocity_error_body_radps;
  const Eigen::Matrix3d& J = in.inertia_true_kgm2;
  const Eigen::Matrix3d J_tilde = J - in.inertia_estimate_kgm2;
  return 0.5 * r.dot(in.Kr * r) + 0.5 * w.dot(J * w) + in.c * (J * w).dot(r) +
         J_tilde.squaredNorm() / (2.0 * in.gamma_inertia);
}

double attitude_lyapunov_v5_rate(const AttitudeLyapunovInputs& in) {
  const Eigen::Vector3d& r = in.attitude_error_rad;
  const Eigen::Vector3d& w = in.angular_velocity_error_body_radps;
  const Eigen::Matrix3d Jl_inv = math::so3_left_jacobian_inverse(r);
  return -in.c * r.dot(Jl_inv.transpose() * (in.Kr * r)) +
         w.dot((in.c * in.inertia_true_kgm2 * Jl_inv - in.Kw) * w) - in.c * r.dot(in.Kw * w);
}

double position_lyapunov_v3(const Eigen::Vector3d& position_error_ned_m,
                            const Eigen::Vector3d& velocity_error_ned_mps, double mass_true_kg,
                            double mass_estimate_kg, double gamma_mass) {
  const double m_tilde = mass_true_kg - mass_estimate_kg;
  return 0.5 * position_error_ned_m.squaredNorm() + 0.5 * velocity_error_ned_mps.squaredNorm() +
         m_tilde * m_tilde / (2.0 * gamma_mass * mass_true_kg);
}

}  // namespace tf::control
