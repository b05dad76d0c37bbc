#pragma once
// Start-up check of the gain condition (4.19) of Theorem 4.5.1:
//   0 < c < min{ sqrt(lambda_r lambda_m / lambda_M^2),                              (4.21)
//                4 lambda_r lambda_w rho_m / (4 lambda_r lambda_M rho_m rho_M + lambda_wbar^2) }  (4.22)
// lambda_r = lambda_min(K_r), lambda_w / lambda_wbar = lambda_min / lambda_max(K_w),
// lambda_m / lambda_M = lambda_min / lambda_max of the TRUE inertia (we use the range the
// design must cover), rho_m / rho_M = constants bounding the J_l(r~)^-T terms of dV5/dt.
//
// rho constants (see libs/control/README.md):
//  - rho_M bounds w~^T J J_l^-1 w~ <= lambda_M rho_M |w~|^2. The thesis takes the upper
//    bound of ||J_l(r~)^-T||_F over |r~| < pi (Fig. 4.2). In closed form
//    ||J_l^-1(theta a)||_F = sqrt(1 + 2 ((theta/2) / sin(theta/2))^2), increasing from
//    sqrt(3) (theta = 0) to sqrt(1 + pi^2 / 2) = 2.4361 (theta -> pi); that supremum is
//    kRhoMax. (The spectral norm, (theta/2)/sin(theta/2) <= pi/2, would also do.)
//  - rho_m bounds r~^T J_l^-T K_r r~ >= lambda_r rho_m |r~|^2. Since J_l(r) r = r, also
//    J_l^-1 r = r and the term equals r~^T K_r r~ exactly, so rho_m = 1 is the tight
//    valid constant. The thesis uses the lower bound of the Frobenius norm
//    (sqrt(3)), which does not bound the quadratic form; we default to 1, which makes
//    the check stricter (never looser) than the thesis's.
#include <Eigen/Core>

namespace tf::control {

inline constexpr double kRhoMin = 1.0;
inline constexpr double kRhoMax = 2.4361449465384197;  // sqrt(1 + pi^2 / 2)

/// ||J_l(r)^-1||_F for a rotation vector of angle theta (rad): closed form above.
double left_jacobian_inverse_frobenius_norm(double theta_rad);

struct GainConditionInputs {
  Eigen::Matrix3d Kr = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d Kw = Eigen::Matrix3d::Identity();
  double inertia_min_eigenvalue_kgm2 = 1.0;  ///< lambda_m of the true inertia
  double inertia_max_eigenvalue_kgm2 = 1.0;  ///< lambda_M of the true inertia
  double c = 0.0;
  double rho_min = kRhoMin;
  double rho_max = kRhoMax;
};

struct GainConditionResult {
  double bound_positive_definite = 0.0;  ///< (4.21): V5 > 0
  double bound_decreasing = 0.0;         ///< (4.22): dV5/dt <= 0
  double c_max = 0.0;                    ///< min of the two
  bool satisfied = false;                ///< 0 < c < c_max
};

GainConditionResult evaluate_gain_condition(const GainConditionInputs& in);

/// Throws std::invalid_argument naming c, K_r, K_w, the inertia range and both bounds if
/// (4.19) does not hold. `who` prefixes the message.
void check_gain_condition(const GainConditionInputs& in, const char* who);

}  // namespace tf::control
