// Left/right Jacobians (2.9)-(2.11): inverse, definition by quadrature, and the
// derivative of exp by finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "so3_samples.hpp"
#include "tf/math/so3.hpp"

namespace tf::math {
namespace {

using test::kSampleCount;
using test::rotation_samples;
constexpr double kPi = std::numbers::pi;

TEST(So3Jacobian, LeftTimesInverseIsIdentity) {
  for (const auto& s : rotation_samples(kSampleCount, 21)) {
    const Mat3 J = so3_left_jacobian(s.phi_rad);
    const Mat3 J_inv = so3_left_jacobian_inverse(s.phi_rad);
    EXPECT_LT((J * J_inv - Mat3::Identity()).norm(), 1e-14);
    EXPECT_LT((J_inv * J - Mat3::Identity()).norm(), 1e-14);
    const Mat3 Jr = so3_right_jacobian(s.phi_rad);
    const Mat3 Jr_inv = so3_right_jacobian_inverse(s.phi_rad);
    EXPECT_LT((Jr * Jr_inv - Mat3::Identity()).norm(), 1e-14);
  }
}

TEST(So3Jacobian, InverseValidBeyondPi) {
  // J_l^-1 is only singular at 2 pi k. Condition grows like 1/(2 pi - theta), so up to
  // 2 pi - 0.1 we allow 1e-12.
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> angle(kPi, 2.0 * kPi - 0.1);
  for (int k = 0; k < 5000; ++k) {
    const Vec3 phi = angle(rng) * test::random_unit_vector(rng);
    const Mat3 product = so3_left_jacobian(phi) * so3_left_jacobian_inverse(phi);
    EXPECT_LT((product - Mat3::Identity()).norm(), 1e-12);
  }
}

TEST(So3Jacobian, StandardIdentities) {
  for (const auto& s : rotation_samples(kSampleCount, 23)) {
    const Vec3& phi = s.phi_rad;
    const Mat3 Jl = so3_left_jacobian(phi);
    // J_l(phi) phi = phi; J_r = J_l^T; J_l = exp(phi) J_r.
    EXPECT_LT((Jl * phi - phi).norm(), 1e-14);
    EXPECT_LT((so3_right_jacobian(phi) - Jl.transpose()).norm(), 1e-15);
    EXPECT_LT((Jl - so3_exp(phi) * so3_right_jacobian(phi)).norm(), 1e-14);
  }
}

/// Gauss-Legendre nodes and weights on [0, 1] (Newton on the Legendre recurrence).
void gauss_legendre_01(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(static_cast<std::size_t>(n), 0.0);
  w.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0;
      double p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[static_cast<std::size_t>(i)] = 0.5 * (1.0 - z);
    w[static_cast<std::size_t>(i)] = 1.0 / ((1.0 - z * z) * dp * dp);
  }
}

TEST(So3Jacobian, LeftJacobianMatchesIntegralDefinition) {
  // (2.9): J_l(phi) = int_0^1 exp(alpha phi^) d alpha, evaluated by 16-point
  // Gauss-Legendre (exact to ~1e-30 for an entire integrand with |phi| <= pi).
  std::vector<double> x;
  std::vector<double> w;
  gauss_legendre_01(16, x, w);
  for (const auto& s : rotation_samples(kSampleCount, 24)) {
    Mat3 J_quad = Mat3::Zero();
    for (std::size_t k = 0; k < x.size(); ++k) {
      J_quad += w[k] * so3_exp(x[k] * s.phi_rad);
    }
    EXPECT_LT((so3_left_jacobian(s.phi_rad) - J_quad).norm(), 1e-14);
  }
}

/// d/de f(e) at e = 0 by Richardson-extrapolated central differences:
/// (4 D(h/2) - D(h)) / 3 has truncation error O(h^4).
template <typename F>
Mat3 derivative_at_zero(F f, double h) {
  const Mat3 d_h = (f(h) - f(-h)) / (2.0 * h);
  const Mat3 d_h2 = (f(0.5 * h) - f(-0.5 * h)) / h;
  return (4.0 * d_h2 - d_h) / 3.0;
}

TEST(So3Jacobian, DerivativeOfExpMatchesLeftAndRightJacobian) {
  // d/de exp(phi + e delta)|_0 = hat(J_l(phi) delta) exp(phi) = exp(phi) hat(J_r delta).
  // Tolerance 1e-10: with h = 1e-3 the O(h^4) truncation is ~1e-12 * |d^5 exp| and the
  // rounding error ~1e-16 / h = 1e-13; 1e-10 keeps margin while still detecting any
  // wrong coefficient (those show up at 1e-3 or larger).
  std::mt19937_64 rng(25);
  constexpr double h = 1e-3;
  double worst = 0.0;
  for (const auto& s : rotation_samples(kSampleCount, 26)) {
    const Vec3 delta = test::random_unit_vector(rng);
    const Vec3& phi = s.phi_rad;
    const Mat3 dR = derivative_at_zero([&](double e) { return so3_exp(phi + e * delta); }, h);
    const Mat3 R = so3_exp(phi);
    const Mat3 left = hat(so3_left_jacobian(phi) * delta) * R;
    const Mat3 right = R * hat(so3_right_jacobian(phi) * delta);
    worst = std::max(worst, (dR - left).norm());
    EXPECT_LT((dR - left).norm(), 1e-10) << "theta " << phi.norm();
    EXPECT_LT((dR - right).norm(), 1e-10) << "theta " << phi.norm();
  }
  RecordProperty("worst_fd_error", std::to_string(worst));
}

TEST(So3Jacobian, SmallAngleApproximationOfRemark) {
  // Remark after (2.11): J_l ~ I + phi^/2 and J_l^-1 ~ I - phi^/2, with O(theta^2) error.
  std::mt19937_64 rng(27);
  for (double theta : {1e-8, 1e-6, 1e-4, 1e-3}) {
    const Vec3 phi = theta * test::random_unit_vector(rng);
    EXPECT_LT((so3_left_jacobian(phi) - (Mat3::Identity() + 0.5 * hat(phi))).norm(),
              theta * theta);
    EXPECT_LT((so3_left_jacobian_inverse(phi) - (Mat3::Identity() - 0.5 * hat(phi))).norm(),
              theta * theta);
  }
}

TEST(So3Jacobian, SeriesAndClosedFormAgreeAtThreshold) {
  // Either side of the 1e-2 rad switch, compare with the quadrature of (2.9) and check
  // the inverse.
  std::vector<double> x;
  std::vector<double> w;
  gauss_legendre_01(16, x, w);
  std::mt19937_64 rng(28);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 axis = test::random_unit_vector(rng);
    for (double theta : {1e-2 * (1.0 - 1e-12), 1e-2 * (1.0 + 1e-12)}) {
      const Vec3 phi = theta * axis;
      Mat3 J_quad = Mat3::Zero();
      for (std::size_t i = 0; i < x.size(); ++i) {
        J_quad += w[i] * so3_exp(x[i] * phi);
      }
      EXPECT_LT((so3_left_jacobian(phi) - J_quad).norm(), 1e-15);
      EXPECT_LT((so3_left_jacobian(phi) * so3_left_jacobian_inverse(phi) -
                 Mat3::Identity()).norm(),
                1e-15);
    }
  }
}

}  // namespace
}  // namespace tf::math
