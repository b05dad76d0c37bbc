#include "tf/disturbance/dryden_filters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tf::disturbance {

double regularized_gamma_p_small_n(int n, double x) {
  if (n < 1 || n > 3) throw std::invalid_argument("regularized_gamma_p_small_n: n in 1..3");
  if (!(x > 0.0)) return 0.0;
  if (n == 1) return -std::expm1(-x);
  if (x < 1.0) {
    // P(n, x) = e^{-x} sum_{k >= n} x^k / k!: no cancellation for small x, where the
    // closed form 1 - e^{-x} sum_{k < n} x^k / k! would lose ~n log10(1/x) digits.
    double term = 1.0;
    for (int k = 1; k <= n; ++k) term *= x / k;
    double sum = 0.0;
    for (int k = n; k < n + 40 && term > 1e-18 * sum; ++k) {
      sum += term;
      term *= x / (k + 1);
    }
    return std::exp(-x) * sum;
  }
  const double head = n == 2 ? 1.0 + x : 1.0 + x + 0.5 * x * x;
  return 1.0 - std::exp(-x) * head;
}

DrydenFirstOrderStep dryden_first_order_step(double u) {
  if (!(u >= 0.0)) throw std::invalid_argument("dryden_first_order_step: u must be >= 0");
  return {std::exp(-u), std::sqrt(-std::expm1(-2.0 * u))};
}

DrydenSecondOrderStep dryden_second_order_step(double u) {
  if (!(u >= 0.0)) throw std::invalid_argument("dryden_second_order_step: u must be >= 0");
  // Unscaled realisation x1' = x2, x2' = -beta^2 x1 - 2 beta x2 + n, scaled by
  // S = diag(2 beta^{3/2}, 2 beta^{1/2}) (stationary covariance I). Then
  //   Phi = e^{-u} [[1 + u, u], [-u, 1 - u]],
  //   Q = S (int_0^dt e^{As} B B^T e^{A^T s} ds) S^T
  //     = [[P3, P2 - P3], [P2 - P3, 2 P1 - 2 P2 + P3]],  P_n = P(n, 2u),
  // evaluated with the regularised incomplete gamma function (accurate as u -> 0,
  // where I - Phi Phi^T would cancel).
  DrydenSecondOrderStep step;
  const double e = std::exp(-u);
  step.Phi << e * (1.0 + u), e * u,
              -e * u, e * (1.0 - u);
  const double P1 = regularized_gamma_p_small_n(1, 2.0 * u);
  const double P2 = regularized_gamma_p_small_n(2, 2.0 * u);
  const double P3 = regularized_gamma_p_small_n(3, 2.0 * u);
  const double q11 = P3;
  const double q12 = P2 - P3;
  const double q22 = 2.0 * P1 - 2.0 * P2 + P3;
  const double l11 = std::sqrt(std::max(q11, 0.0));
  const double l21 = l11 > 0.0 ? q12 / l11 : 0.0;
  const double l22 = std::sqrt(std::max(q22 - l21 * l21, 0.0));
  step.noise_cholesky << l11, 0.0,
                         l21, l22;
  return step;
}

Eigen::Vector2d dryden_second_order_output() { return {0.5, 0.5 * std::sqrt(3.0)}; }

}  // namespace tf::disturbance
