#include <gtest/gtest.h>

#include <random>

#include "tf/control/projection.hpp"

namespace tf::control {
namespace {

using Vec1 = Eigen::Matrix<double, 1, 1>;
using Vec3 = Eigen::Vector3d;

TEST(Projection, ThesisFunctionValues) {
  // Thesis Prop. 4.4.1: h = (m^2 - m0^2) / (2 eps m0 + eps^2), centre 0.
  const BallProjectionParams p{0.1, 0.02};
  EXPECT_NEAR(projection_h<1>(Vec1(0.1), Vec1(0.0), p), 0.0, 1e-15);
  EXPECT_NEAR(projection_h<1>(Vec1(0.12), Vec1(0.0), p), 1.0, 1e-12);
  EXPECT_NEAR(projection_h<1>(Vec1(0.05), Vec1(0.0), p), (0.0025 - 0.01) / (0.004 + 0.0004), 1e-12);
}

TEST(Projection, RateUnchangedInsideOrWhenPointingInwards) {
  const BallProjectionParams p{1.0, 0.5};
  bool active = true;
  const Vec3 inside(0.3, -0.2, 0.1);
  const Vec3 y(5.0, 1.0, -2.0);
  EXPECT_LT((projected_rate<3>(inside, y, Vec3::Zero(), p, 2.0, &active) - 2.0 * y).norm(), 1e-15);
  EXPECT_FALSE(active);
  // In the band (0 < h < 1) with an inward update: unchanged.
  const Vec3 band(1.2, 0.0, 0.0);
  EXPECT_LT((projected_rate<3>(band, Vec3(-1.0, 3.0, 0.0), Vec3::Zero(), p, 1.0, &active) -
             Vec3(-1.0, 3.0, 0.0)).norm(), 1e-15);
  EXPECT_FALSE(active);
}

TEST(Projection, OutwardRateFadesToTangentialOnTheOuterBoundary) {
  const BallProjectionParams p{1.0, 0.5};
  const Vec3 centre(1.0, 2.0, 3.0);
  const Vec3 on_outer = centre + Vec3(0.0, 1.5, 0.0);  // h = 1
  bool active = false;
  const Vec3 rate = projected_rate<3>(on_outer, Vec3(0.4, 2.0, 0.0), centre, p, 1.0, &active);
  EXPECT_TRUE(active);
  EXPECT_NEAR(rate.y(), 0.0, 1e-12);  // radial part removed
  EXPECT_NEAR(rate.x(), 0.4, 1e-12);  // tangential part kept
  // Half way through the band the radial part is scaled by 1 - h.
  const Vec3 mid = centre + Vec3(0.0, 1.25, 0.0);
  const double h = projection_h<3>(mid, centre, p);
  const Vec3 rate_mid = projected_rate<3>(mid, Vec3(0.0, 2.0, 0.0), centre, p, 1.0);
  EXPECT_NEAR(rate_mid.y(), 2.0 * (1.0 - h), 1e-12);
}

TEST(Projection, EulerStepsNeverLeaveTheOuterBall) {
  // Adversarial seeded updates, large steps: the discrete estimate must stay in the set.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const BallProjectionParams p{0.03, 0.01};
  const Vec3 centre(0.05, 0.0, 0.0);
  Vec3 theta = centre;
  double max_dist = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 y = Vec3(n(rng), n(rng), n(rng)) + Vec3(3.0, 0.0, 0.0);  // drift outwards
    theta = projected_euler_step<3>(theta, y, centre, p, 0.5, 0.01).value;
    max_dist = std::max(max_dist, (theta - centre).norm());
  }
  EXPECT_LE(max_dist, p.radius + p.epsilon + 1e-15);
  EXPECT_GT(max_dist, p.radius);  // the drift did push it into the band
}

TEST(Projection, ValidateNamesTheField) {
  try {
    BallProjectionParams{0.0, 0.1}.validate("mass_projection");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mass_projection.radius"), std::string::npos);
  }
  EXPECT_THROW(BallProjectionParams({1.0, -1.0}).validate("x"), std::invalid_argument);
}

}  // namespace
}  // namespace tf::control
