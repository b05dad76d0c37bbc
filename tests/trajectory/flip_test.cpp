#include <gtest/gtest.h>

#include <cmath>

#include "tf/math/so3.hpp"
#include "tf/trajectory/flip.hpp"

namespace tf::trajectory {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Flip, MatchesThesisRodriguesFormula) {
  const FlipTrajectory flip{FlipParams{}};
  EXPECT_NEAR(flip.duration_s(), 0.5, 1e-15);  // one turn at 4 pi rad/s
  const Eigen::Vector3d phi(0.0, 1.0, 0.0);
  const Eigen::Matrix3d phi_hat = math::hat(phi);
  for (double t = 0.0; t < 0.5; t += 0.01) {
    // Thesis 4.6.2: R_d = I + sin(4 pi t) phi^ + (1 - cos(4 pi t)) (phi phi^T - I).
    const Eigen::Matrix3d expected = Eigen::Matrix3d::Identity() + std::sin(4 * kPi * t) * phi_hat +
                                     (1.0 - std::cos(4 * kPi * t)) *
                                         (phi * phi.transpose() - Eigen::Matrix3d::Identity());
    const ReferencePoint r = flip.sample(t);
    EXPECT_EQ(r.mode, ReferenceMode::kAttitude);
    EXPECT_LT((r.attitude.R_ned_from_desired - expected).norm(), 1e-12) << t;
  }
  // Half way through the vehicle is upside down: body z points up (-z NED).
  EXPECT_LT((flip.sample(0.25).attitude.R_ned_from_desired.col(2) + Eigen::Vector3d::UnitZ()).norm(),
            1e-12);
  EXPECT_LT((flip.sample(0.5).attitude.R_ned_from_desired - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_LT(flip.sample(0.6).attitude.angular_velocity_desired_radps.norm(), 1e-15);
}

TEST(Flip, AngularVelocityMatchesFiniteDifferenceOfAttitude) {
  FlipParams p;
  p.axis_body = Eigen::Vector3d(0.3, 1.0, -0.2);
  p.yaw_rad = 0.7;
  p.turns = 2.0;
  const FlipTrajectory flip{p};
  const double h = 1e-6;
  for (double t = 0.05; t < flip.duration_s() - 0.05; t += 0.1) {
    const Eigen::Matrix3d R = flip.sample(t).attitude.R_ned_from_desired;
    const Eigen::Matrix3d dR =
        (flip.sample(t + h).attitude.R_ned_from_desired - flip.sample(t - h).attitude.R_ned_from_desired) /
        (2.0 * h);
    // R' = R hat(w_D)  =>  w_D = vee(R^T R').
    const Eigen::Vector3d w_fd = math::vee(R.transpose() * dR);
    EXPECT_LT((w_fd - flip.sample(t).attitude.angular_velocity_desired_radps).norm(), 1e-6) << t;
  }
  EXPECT_FALSE(flip.sample(0.1).attitude.thrust_N.has_value());
}

TEST(Flip, ValidateRejectsZeroRate) {
  FlipParams p;
  p.rotation_rate_radps = 0.0;
  EXPECT_THROW(FlipTrajectory{p}, std::invalid_argument);
  FlipParams q;
  q.thrust_N = -1.0;
  EXPECT_THROW(FlipTrajectory{q}, std::invalid_argument);
}

}  // namespace
}  // namespace tf::trajectory
