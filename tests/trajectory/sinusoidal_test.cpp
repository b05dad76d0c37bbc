#include <gtest/gtest.h>

#include <cmath>

#include "tf/trajectory/sinusoidal.hpp"
#include "finite_difference.hpp"

namespace tf::trajectory {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Sinusoidal, ThesisCh4FigureEightFormula) {
  const SinusoidalTrajectory fig8 = make_thesis_ch4_figure_eight();
  for (double t = 0.0; t < 40.0; t += 1.3) {
    const ReferencePoint r = fig8.sample(t);
    EXPECT_NEAR(r.position_ned_m.x(), 8.0 * std::cos(0.35 * t), 1e-12);
    EXPECT_NEAR(r.position_ned_m.y(), 8.0 * std::sin(0.7 * t), 1e-12);
    EXPECT_NEAR(r.position_ned_m.z(), -4.0, 1e-12);
    EXPECT_NEAR(r.velocity_ned_mps.x(), -8.0 * 0.35 * std::sin(0.35 * t), 1e-12);
    EXPECT_NEAR(r.velocity_ned_mps.y(), 8.0 * 0.7 * std::cos(0.7 * t), 1e-12);
    EXPECT_NEAR(r.snap_ned_mps4.y(), 8.0 * std::pow(0.7, 4) * std::sin(0.7 * t), 1e-12);
    EXPECT_EQ(r.yaw_rad, 0.0);
    EXPECT_EQ(r.mode, ReferenceMode::kPosition);
  }
  EXPECT_TRUE(std::isinf(fig8.duration_s()));
}

TEST(Sinusoidal, ThesisCh5FigureEightFormula) {
  const SinusoidalTrajectory fig8 = make_thesis_ch5_figure_eight(20.0);
  EXPECT_DOUBLE_EQ(fig8.duration_s(), 20.0);
  for (double t = 0.0; t < 20.0; t += 0.7) {
    const ReferencePoint r = fig8.sample(t);
    EXPECT_NEAR(r.position_ned_m.x(), std::cos(0.5 * t), 1e-12);
    EXPECT_NEAR(r.position_ned_m.y(), std::sin(t), 1e-12);
    EXPECT_NEAR(r.position_ned_m.z(), -5.0, 1e-12);
    EXPECT_NEAR(r.acceleration_ned_mps2.x(), -0.25 * std::cos(0.5 * t), 1e-12);
    EXPECT_NEAR(r.jerk_ned_mps3.y(), -std::cos(t), 1e-12);
  }
}

TEST(Sinusoidal, ThesisEllipticalHelixFormula) {
  const SinusoidalTrajectory helix = make_thesis_elliptical_helix();
  const double w = kPi / 7.0;
  EXPECT_TRUE(helix.sample(0.0).position_ned_m.isApprox(Eigen::Vector3d(0.0, 0.0, -5.0)));
  for (double t = 0.0; t < 30.0; t += 0.9) {
    const ReferencePoint r = helix.sample(t);
    EXPECT_NEAR(r.position_ned_m.x(), t, 1e-12);
    EXPECT_NEAR(r.position_ned_m.y(), std::sin(w * t), 1e-12);
    EXPECT_NEAR(r.position_ned_m.z(), -4.0 - std::cos(w * t), 1e-12);
    EXPECT_NEAR(r.velocity_ned_mps.x(), 1.0, 1e-12);
    EXPECT_NEAR(r.acceleration_ned_mps2.x(), 0.0, 1e-12);
    EXPECT_NEAR(r.yaw_rad, std::sin(0.3 * t), 1e-12);
    EXPECT_NEAR(r.yaw_rate_radps, 0.3 * std::cos(0.3 * t), 1e-12);
    EXPECT_NEAR(r.yaw_acceleration_radps2, -0.09 * std::sin(0.3 * t), 1e-12);
  }
}

TEST(Sinusoidal, AnalyticDerivativesMatchFiniteDifferences) {
  const SinusoidalTrajectory trajs[] = {make_thesis_ch4_figure_eight(), make_thesis_ch5_figure_eight(),
                                        make_thesis_elliptical_helix()};
  const char* names[] = {"ch4 figure-8", "ch5 figure-8", "helix"};
  for (int i = 0; i < 3; ++i) {
    for (double t = 0.5; t < 25.0; t += 1.7) {
      testing::expect_derivatives_match_finite_differences(trajs[i], t, names[i]);
    }
  }
}

TEST(Sinusoidal, RejectsNonFiniteCoefficients) {
  SinusoidalParams p;
  p.position_ned_m[1].amplitude = std::nan("");
  EXPECT_THROW(SinusoidalTrajectory{p}, std::invalid_argument);
  SinusoidalParams q;
  q.duration_s = 0.0;
  EXPECT_THROW(SinusoidalTrajectory{q}, std::invalid_argument);
}

}  // namespace
}  // namespace tf::trajectory
