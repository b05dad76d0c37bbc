#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tf/control/adaptive_geometric_controller.hpp"
#include "tf/control/gain_condition.hpp"
#include "tf/math/so3.hpp"

namespace tf::control {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(GainCondition, FrobeniusNormOfInverseLeftJacobianMatchesFig42Bounds) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    Eigen::Vector3d axis(u(rng), u(rng), u(rng));
    axis.normalize();
    const double theta = (k + 0.5) / 200.0 * kPi;
    const double numeric = math::so3_left_jacobian_inverse(theta * axis).norm();
    EXPECT_NEAR(left_jacobian_inverse_frobenius_norm(theta), numeric, 1e-10);
    EXPECT_GE(numeric, std::sqrt(3.0) - 1e-12);
    EXPECT_LE(numeric, kRhoMax);
  }
  EXPECT_NEAR(kRhoMax, std::sqrt(1.0 + kPi * kPi / 2.0), 1e-15);
}

TEST(GainCondition, RhoMinOneIsTightForTheQuadraticForm) {
  // r^T J_l(r)^-T K_r r == r^T K_r r, because J_l(r) r = r.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.8, 1.8);
  const Eigen::Matrix3d Kr = Eigen::Vector3d(1.0, 2.0, 5.0).asDiagonal();
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d r(u(rng), u(rng), u(rng));
    EXPECT_NEAR(r.dot(math::so3_left_jacobian_inverse(r).transpose() * Kr * r), r.dot(Kr * r), 1e-10);
  }
}

TEST(GainCondition, BoundsFollowTheClosedForm) {
  GainConditionInputs in;
  in.Kr = 2.0 * Eigen::Matrix3d::Identity();
  in.Kw = Eigen::Vector3d(1.0, 1.5, 3.0).asDiagonal();
  in.inertia_min_eigenvalue_kgm2 = 0.5;
  in.inertia_max_eigenvalue_kgm2 = 2.0;
  in.c = 0.01;
  const GainConditionResult r = evaluate_gain_condition(in);
  EXPECT_NEAR(r.bound_positive_definite, std::sqrt(2.0 * 0.5 / 4.0), 1e-15);
  EXPECT_NEAR(r.bound_decreasing, 4.0 * 2.0 * 1.0 / (4.0 * 2.0 * 2.0 * kRhoMax + 9.0), 1e-15);
  EXPECT_DOUBLE_EQ(r.c_max, std::min(r.bound_positive_definite, r.bound_decreasing));
  EXPECT_TRUE(r.satisfied);
}

TEST(GainCondition, ViolationThrowsNamingGainsAndBound) {
  AdaptiveGeometricParams p = AdaptiveGeometricParams::thesis_parrot_mini();
  EXPECT_NO_THROW(AdaptiveGeometricController{p});
  p.c_per_s = 5.0;  // far above the 0.167 bound
  try {
    AdaptiveGeometricController controller(p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("(4.19)"), std::string::npos) << what;
    EXPECT_NE(what.find("c_per_s"), std::string::npos) << what;
    EXPECT_NE(what.find("c = 5"), std::string::npos) << what;
    EXPECT_NE(what.find("0.16"), std::string::npos) << what;  // the (4.22) bound
    EXPECT_NE(what.find("Kr"), std::string::npos) << what;
  }
  // The log-map baseline does not adapt J, so c is irrelevant there.
  EXPECT_NO_THROW(AdaptiveGeometricController{p.without_adaptation()});
}

}  // namespace
}  // namespace tf::control
