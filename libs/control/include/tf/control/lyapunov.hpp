#pragma once
// Lyapunov functions of Theorems 4.4.1 and 4.5.1, for tests and diagnostics.
//
// Attitude (Thm 4.5.1):
//   V5 = 1/2 r~^T K_r r~ + 1/2 w~^T J w~ + c (J w~)^T r~ + 1/(2 gamma_J) ||J - J_bar||_F^2
// and, along the closed loop (4.13), (4.14), (4.17) with the unprojected law (4.18),
//   dV5/dt = -c r~^T J_l(r~)^-T K_r r~ + w~^T (c J J_l(r~)^-1 - K_w) w~ - c r~^T K_w w~,
// which is <= 0 under (4.19). J is the TRUE inertia (constant).
//
// Position (Thm 4.4.1): V3 = 1/2 |p~|^2 + 1/2 |v~|^2 + (m - m_bar)^2 / (2 gamma_m m),
//   dV3/dt = -p~^T K_p p~ - v~^T K_v v~ (with the thrust vector realised exactly).
#include <Eigen/Core>

namespace tf::control {

struct AttitudeLyapunovInputs {
  Eigen::Vector3d attitude_error_rad = Eigen::Vector3d::Zero();               ///< r~ (4.11)
  Eigen::Vector3d angular_velocity_error_body_radps = Eigen::Vector3d::Zero(); ///< w~ (4.12)
  Eigen::Matrix3d inertia_true_kgm2 = Eigen::Matrix3d::Identity();            ///< J
  Eigen::Matrix3d inertia_estimate_kgm2 = Eigen::Matrix3d::Identity();        ///< J_bar
  Eigen::Matrix3d Kr = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d Kw = Eigen::Matrix3d::Identity();
  double c = 0.0;
  double gamma_inertia = 1.0;
};

double attitude_lyapunov_v5(const AttitudeLyapunovInputs& in);
/// Closed-form dV5/dt of the file comment.
double attitude_lyapunov_v5_rate(const AttitudeLyapunovInputs& in);

double position_lyapunov_v3(const Eigen::Vector3d& position_error_ned_m,
                            const Eigen::Vector3d& velocity_error_ned_mps, double mass_true_kg,
                            double mass_estimate_kg, double gamma_mass);

}  // namespace tf::control
