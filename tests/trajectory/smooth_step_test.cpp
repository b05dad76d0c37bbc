#include <gtest/gtest.h>

#include <cmath>

#include "tf/trajectory/point_to_point.hpp"
#include "tf/trajectory/smooth_step.hpp"
#include "finite_difference.hpp"

namespace tf::trajectory {
namespace {

TEST(SmoothStep, EndpointsAndVanishingDerivatives) {
  const auto at0 = smooth_step_c4(0.0);
  const auto at1 = smooth_step_c4(1.0);
  EXPECT_DOUBLE_EQ(at0[0], 0.0);
  EXPECT_DOUBLE_EQ(at1[0], 1.0);
  // Just inside the interval the polynomial itself must already be flat to 4th order.
  const double e = 1e-3;
  const auto near0 = smooth_step_c4(e);
  const auto near1 = smooth_step_c4(1.0 - e);
  for (int k = 1; k <= 4; ++k) {
    // Leading term 126 s^5: sigma^(k)(e) ~ 126 * 5!/(5-k)! e^(5-k), i.e. derivatives
    // 1..4 vanish at 0 (and, by the symmetry sigma(1 - s) = 1 - sigma(s), at 1).
    double leading = 126.0 * std::pow(e, 5 - k);
    for (int j = 0; j < k; ++j) leading *= 5 - j;
    const std::size_t i = static_cast<std::size_t>(k);
    EXPECT_NEAR(near0[i], leading, 0.02 * leading) << k;
    EXPECT_NEAR(std::abs(near1[i]), leading, 0.02 * leading) << k;
  }
  EXPECT_NEAR(smooth_step_c4(0.5)[0], 0.5, 1e-15);
  EXPECT_NEAR(smooth_step_c4(0.5)[1], kSmoothStepPeakSlope, 1e-12);
}

TEST(SmoothStep, DerivativesMatchFiniteDifferences) {
  const double h = 1e-5;
  for (double s = 0.05; s < 1.0; s += 0.05) {
    const auto p = smooth_step_c4(s + h);
    const auto m = smooth_step_c4(s - h);
    const auto c = smooth_step_c4(s);
    for (std::size_t k = 1; k < 5; ++k) {
      const double fd = (p[k - 1] - m[k - 1]) / (2.0 * h);
      EXPECT_NEAR(fd, c[k], 1e-6 * (1.0 + std::abs(c[k]))) << "s = " << s << " k = " << k;
    }
  }
}

TEST(PointToPoint, TakeoffRestToRestAndDerivatives) {
  const PointToPointTrajectory takeoff = make_takeoff(Eigen::Vector3d(1.0, 2.0, 0.0), 4.0, 5.0, 0.3);
  const ReferencePoint start = takeoff.sample(0.0);
  const ReferencePoint end = takeoff.sample(5.0);
  EXPECT_TRUE(start.position_ned_m.isApprox(Eigen::Vector3d(1.0, 2.0, 0.0)));
  EXPECT_TRUE(end.position_ned_m.isApprox(Eigen::Vector3d(1.0, 2.0, -4.0)));  // 4 m up
  for (int k = 1; k < kPositionDerivatives; ++k) {
    EXPECT_LT(start.position_derivative(k).norm(), 1e-12);
    EXPECT_LT(end.position_derivative(k).norm(), 1e-12);
  }
  EXPECT_DOUBLE_EQ(end.yaw_rad, 0.3);
  // Peak climb speed is 4 * 315 / (128 * 5) m/s at mid-time, upwards (negative z).
  EXPECT_NEAR(takeoff.sample(2.5).velocity_ned_mps.z(), -4.0 * kSmoothStepPeakSlope / 5.0, 1e-12);
  for (double t = 0.1; t < 5.0; t += 0.37) {
    testing::expect_derivatives_match_finite_differences(takeoff, t, "takeoff");
  }
  testing::expect_continuous_at(takeoff, 0.0, "takeoff start");
  testing::expect_continuous_at(takeoff, 5.0, "takeoff end");
}

TEST(PointToPoint, LandingEndsOnTheGround) {
  const PointToPointTrajectory landing = make_landing(Eigen::Vector3d(0.0, 0.0, -3.0), 4.0);
  EXPECT_NEAR(landing.sample(4.0).position_ned_m.z(), 0.0, 1e-15);
  EXPECT_GT(landing.sample(2.0).velocity_ned_mps.z(), 0.0);  // descending = +z
  EXPECT_THROW(make_landing(Eigen::Vector3d(0.0, 0.0, 1.0), 4.0), std::invalid_argument);
  EXPECT_THROW(make_takeoff(Eigen::Vector3d::Zero(), -1.0, 4.0), std::invalid_argument);
  EXPECT_NEAR(point_to_point_duration_for_peak_speed(4.0, 1.0), 4.0 * 315.0 / 128.0, 1e-12);
}

TEST(PointToPoint, ValidateNamesTheField) {
  PointToPointParams p;
  p.duration_s = 0.0;
  try {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("duration_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace tf::trajectory
