// Gain condition (4.19) of Theorem 4.5.1.
#include "tf/control/gain_condition.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace tf::control {

double left_jacobian_inverse_frobenius_norm(double theta_rad) {
  // J_l^-1 acts as the identity along the axis and, in the plane normal to it, as
  // (theta/2) cot(theta/2) I - (theta/2) K with K a quarter turn: both singular values
  // there are (theta/2) / sin(theta/2).
  const double half = 0.5 * std::abs(theta_rad);
  const double ratio = half < 1e-8 ? 1.0 : half / std::sin(half);
  return std::sqrt(1.0 + 2.0 * ratio * ratio);
}

GainConditionResult evaluate_gain_condition(const GainConditionInputs& in) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> kr(0.5 * (in.Kr + in.Kr.transpose()),
                                                          Eigen::EigenvaluesOnly);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> kw(0.5 * (in.Kw + in.Kw.transpose()),
                                                          Eigen::EigenvaluesOnly);
  const double lambda_r = kr.eigenvalues().minCoeff();
  const double lambda_w = kw.eigenvalues().minCoeff();
  const double lambda_w_bar = kw.eigenvalues().maxCoeff();
  const double lambda_m = in.inertia_min_eigenvalue_kgm2;
  const double lambda_M = in.inertia_max_eigenvalue_kgm2;
  GainConditionResult out;
  out.bound_positive_definite = std::sqrt(lambda_r * lambda_m / (lambda_M * lambda_M));
  out.bound_decreasing = 4.0 * lambda_r * lambda_w * in.rho_min /
                         (4.0 * lambda_r * lambda_M * in.rho_min * in.rho_max + lambda_w_bar * lambda_w_bar);
  out.c_max = std::min(out.bound_positive_definite, out.bound_decreasing);
  out.satisfied = lambda_r > 0.0 && lambda_w > 0.0 && in.c > 0.0 && in.c < out.c_max;
  return out;
}

void check_gain_condition(const GainConditionInputs& in, const char* who) {
  const GainConditionResult r = evaluate_gain_condition(in);
  if (r.satisfied) {
    return;
  }
  std::ostringstream msg;
  msg << who << ": gain condition (4.19) violated: need 0 < c < min(" << r.bound_positive_definite
      << " [(4.21), V5 > 0], " << r.bound_decreasing << " [(4.22), dV5/dt <= 0]) = " << r.c_max
      << ", got c = " << in.c << " (K_r diag " << in.Kr.diagonal().transpose()
      << " diag, K_w diag " << in.Kw.diagonal().transpose() << ", true inertia eigenvalues in ["
      << in.inertia_min_eigenvalue_kgm2 << ", " << in.inertia_max_eigenvalue_kgm2
      << "] kg m^2, rho_m " << in.rho_min << ", rho_M " << in.rho_max
      << "); lower c or raise K_r / K_w";
  throw std::invalid_argument(msg.str());
}

}  // namespace tf::control
