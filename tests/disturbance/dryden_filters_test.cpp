// Exact discretisation of the Dryden forming filters against the analytic model.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tf/disturbance/dryden_filters.hpp"

namespace tf::disturbance {
namespace {

const std::vector<double> kU = {1e-9, 1e-6, 1e-4, 1e-2, 0.05, 0.3, 0.5, 1.0, 2.0, 10.0, 100.0};

TEST(DrydenFilters, FirstOrderIsExactOrnsteinUhlenbeck) {
  for (double u : kU) {
    const auto s = dryden_first_order_step(u);
    EXPECT_NEAR(s.a, std::exp(-u), 1e-16);
    // Stationarity: a^2 + g^2 = 1 (variance preserved for any step).
    EXPECT_NEAR(s.a * s.a + s.noise_gain * s.noise_gain, 1.0, 1e-15) << "u " << u;
  }
  // Small-u accuracy of the gain: g^2 = 1 - e^{-2u} = 2u (1 - u + 2u^2/3 - ...), relative.
  const double u = 1e-9;
  const double ref = std::sqrt(2.0 * u * (1.0 - u + 2.0 * u * u / 3.0));
  EXPECT_NEAR(dryden_first_order_step(u).noise_gain, ref, 1e-15 * ref);
}

TEST(DrydenFilters, SecondOrderPreservesIdentityCovariance) {
  for (double u : kU) {
    const auto s = dryden_second_order_step(u);
    const Eigen::Matrix2d Q = s.noise_cholesky * s.noise_cholesky.transpose();
    EXPECT_LT((s.Phi * s.Phi.transpose() + Q - Eigen::Matrix2d::Identity()).norm(), 1e-14)
        << "u " << u;
  }
}

TEST(DrydenFilters, SecondOrderAutocorrelationMatchesModel) {
  // Output y = c . xi with c = (1, sqrt 3)/2; with stationary covariance I,
  // E[y_k y_0] / sigma^2 = c^T Phi(u)^k c, which must equal (1 - k u/2) e^{-k u}.
  const Eigen::Vector2d c = dryden_second_order_output();
  EXPECT_NEAR(c.squaredNorm(), 1.0, 1e-15);
  for (double u : {0.01, 0.05, 0.2, 1.0}) {
    const auto s = dryden_second_order_step(u);
    Eigen::Matrix2d Phi_k = Eigen::Matrix2d::Identity();
    for (int k = 0; k <= 200; ++k) {
      const double tau = k * u;  // beta tau
      EXPECT_NEAR(c.dot(Phi_k * c), (1.0 - 0.5 * tau) * std::exp(-tau), 1e-12)
          << "u " << u << " k " << k;
      Phi_k = s.Phi * Phi_k;
    }
    // Semigroup: Phi(u)^2 = Phi(2u).
    EXPECT_LT((s.Phi * s.Phi - dryden_second_order_step(2.0 * u).Phi).norm(), 1e-15);
  }
}

TEST(DrydenFilters, NoiseCovarianceMatchesQuadrature) {
  // Independent route: Q(u) = 4 int_0^u [r^2, r(1-r); r(1-r), (1-r)^2] e^{-2r} dr
  // (the scaled state's impulse response), by composite 8-point Gauss-Legendre.
  // Compared entry-wise relative to the entry's size, which checks the small-u
  // accuracy where 1 - Phi Phi^T would have cancelled.
  const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                        -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                        0.7966664774136267,  0.9602898564975363};
  const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                        0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                        0.2223810344533745, 0.1012285362903763};
  for (double u : {1e-6, 1e-3, 0.05, 0.5, 3.0}) {
    Eigen::Matrix2d Q_quad = Eigen::Matrix2d::Zero();
    const int panels = 200;
    const double h = u / panels;
    for (int p = 0; p < panels; ++p) {
      for (int i = 0; i < 8; ++i) {
        const double r = (p + 0.5) * h + 0.5 * h * gx[i];
        Eigen::Vector2d g(r, 1.0 - r);
        Q_quad += 0.5 * h * gw[i] * 4.0 * std::exp(-2.0 * r) * (g * g.transpose());
      }
    }
    const auto s = dryden_second_order_step(u);
    const Eigen::Matrix2d Q = s.noise_cholesky * s.noise_cholesky.transpose();
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(Q(i, j), Q_quad(i, j), 1e-11 * std::abs(Q_quad(i, j)) + 1e-300)
            << "u " << u << " (" << i << "," << j << ")";
      }
    }
  }
}

TEST(DrydenFilters, IncompleteGammaBranchesAgree) {
  // Series (x < 1) and closed form (x >= 1) meet at x = 1.
  for (int n = 2; n <= 3; ++n) {
    const double below = regularized_gamma_p_small_n(n, std::nextafter(1.0, 0.0));
    const double above = regularized_gamma_p_small_n(n, 1.0);
    EXPECT_NEAR(below, above, 1e-15);
  }
  EXPECT_NEAR(regularized_gamma_p_small_n(2, 1.0), 1.0 - 2.0 / std::exp(1.0), 1e-16);
  // Independent series gamma(3, x) / 2 = x^3/6 - x^4/8 + x^5/20 - ... (relative 1e-13).
  const double x = 1e-5;
  const double ref = x * x * x / 6.0 - x * x * x * x / 8.0 + x * x * x * x * x / 20.0;
  EXPECT_NEAR(regularized_gamma_p_small_n(3, x), ref, 1e-13 * ref);
}

}  // namespace
}  // namespace tf::disturbance
