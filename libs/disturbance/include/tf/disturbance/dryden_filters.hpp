#pragma once
// Exact discretisation of the MIL-F-8785C Dryden forming filters (used by
// DrydenTurbulence, public so the tests can check it against the analytic model).
//
// With beta = V / L (V airspeed, L scale length) and unit white noise, the forming
// filters of the three turbulence components are
//   longitudinal:        G_u(s) = sigma sqrt(2 beta) / (s + beta)
//   lateral / vertical:  G_v(s) = sigma sqrt(beta) (sqrt(3) s + beta) / (s + beta)^2
// (MIL-F-8785C spectra Phi_u = sigma^2 (2L/(pi V)) / (1 + (L w/V)^2) and
//  Phi_v = sigma^2 (L/(pi V)) (1 + 3 (L w/V)^2) / (1 + (L w/V)^2)^2), whose
// autocorrelations are R_u(tau) = sigma^2 e^{-beta tau} and
// R_v(tau) = sigma^2 (1 - beta tau / 2) e^{-beta tau}.
//
// The states are scaled so that their stationary covariance is the identity; then the
// exact discretisation (the continuous process sampled every dt, no approximation)
// depends only on u = beta dt:
//   xi[k+1] = Phi(u) xi[k] + chol(Q(u)) n[k],  n ~ N(0, I),  Q = I - Phi Phi^T,
// stable and exact for any dt > 0, and a change of sigma or L between steps does not
// create a transient (sigma only scales the output).
#include <Eigen/Core>

namespace tf::disturbance {

/// First-order channel: xi[k+1] = a xi[k] + noise_gain n[k]; output sigma xi.
struct DrydenFirstOrderStep {
  double a = 1.0;           // e^{-u}
  double noise_gain = 0.0;  // sqrt(1 - e^{-2u})
};

/// Second-order channel: xi[k+1] = Phi xi[k] + noise_cholesky n[k];
/// output sigma (xi_1 + sqrt(3) xi_2) / 2.
struct DrydenSecondOrderStep {
  Eigen::Matrix2d Phi = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d noise_cholesky = Eigen::Matrix2d::Zero();  // lower triangular
};

/// u = V dt / L >= 0.
[[nodiscard]] DrydenFirstOrderStep dryden_first_order_step(double u);
[[nodiscard]] DrydenSecondOrderStep dryden_second_order_step(double u);
/// Output weights of the second-order channel, (1, sqrt 3) / 2.
[[nodiscard]] Eigen::Vector2d dryden_second_order_output();

/// Regularised lower incomplete gamma P(n, x) for n = 1, 2, 3 (accurate for small x).
[[nodiscard]] double regularized_gamma_p_small_n(int n, double x);

}  // namespace tf::disturbance
