#include <gtest/gtest.h>

#include <cmath>

#include "tf/control/desired_attitude.hpp"
#include "tf/math/so3.hpp"

namespace tf::control {
namespace {

using Vec3 = Eigen::Vector3d;

TEST(DesiredAttitude, HoverIsLevelWithTheRequestedYaw) {
  ThrustVectorDerivatives f;
  f.force_ned_N = Vec3(0.0, 0.0, -10.0);  // pointing up
  const DesiredAttitude d = desired_attitude_from_thrust(f, 0.0, 0.0, 0.0, Vec3::UnitZ());
  EXPECT_LT((d.R_ned_from_desired - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_LT(d.angular_velocity_desired_radps.norm(), 1e-15);
  EXPECT_FALSE(d.degenerate);
  const DesiredAttitude yawed = desired_attitude_from_thrust(f, 0.8, 0.3, 0.0, Vec3::UnitZ());
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(0.8, Vec3::UnitZ()).toRotationMatrix();
  EXPECT_LT((yawed.R_ned_from_desired - Rz).norm(), 1e-14);
  // A pure yaw rate about the (vertical) body z-axis.
  EXPECT_LT((yawed.angular_velocity_desired_radps - Vec3(0.0, 0.0, 0.3)).norm(), 1e-14);
}

TEST(DesiredAttitude, BodyZIsOppositeToTheForce) {
  ThrustVectorDerivatives f;
  f.force_ned_N = Vec3(2.0, -1.0, -9.0);
  const DesiredAttitude d = desired_attitude_from_thrust(f, 0.4, 0.0, 0.0, Vec3::UnitZ());
  EXPECT_LT((d.R_ned_from_desired.col(2) + f.force_ned_N.normalized()).norm(), 1e-15);
  EXPECT_LT((d.R_ned_from_desired.transpose() * d.R_ned_from_desired - Eigen::Matrix3d::Identity()).norm(),
            1e-14);
  EXPECT_NEAR(d.R_ned_from_desired.determinant(), 1.0, 1e-14);
  // (5.9b): x_d = j_c x k_b / |.| is normal to the heading's side axis j_c.
  const Vec3 j_c(-std::sin(0.4), std::cos(0.4), 0.0);
  EXPECT_NEAR(j_c.dot(d.R_ned_from_desired.col(0)), 0.0, 1e-15);
}

/// F(t), psi(t) smooth test signals with analytic derivatives.
struct Signal {
  static ThrustVectorDerivatives force(double t) {
    ThrustVectorDerivatives f;
    f.force_ned_N = Vec3(3.0 * std::sin(1.1 * t), 2.0 * std::cos(0.7 * t), -9.0 + std::sin(2.0 * t));
    f.force_rate_ned_Nps = Vec3(3.3 * std::cos(1.1 * t), -1.4 * std::sin(0.7 * t), 2.0 * std::cos(2.0 * t));
    f.force_acceleration_ned_Nps2 =
        Vec3(-3.63 * std::sin(1.1 * t), -0.98 * std::cos(0.7 * t), -4.0 * std::sin(2.0 * t));
    return f;
  }
  static double yaw(double t) { return 0.5 * std::sin(0.9 * t) + 0.2 * t; }
  static double yaw_rate(double t) { return 0.45 * std::cos(0.9 * t) + 0.2; }
  static double yaw_acc(double t) { return -0.405 * std::sin(0.9 * t); }
  static DesiredAttitude at(double t) {
    return desired_attitude_from_thrust(force(t), yaw(t), yaw_rate(t), yaw_acc(t), Vec3::UnitZ());
  }
};

TEST(DesiredAttitude, RatesMatchFiniteDifferencesOfTheAttitude) {
  const double h = 1e-5;
  for (double t = 0.0; t < 10.0; t += 0.37) {
    const DesiredAttitude d = Signal::at(t);
    const DesiredAttitude p = Signal::at(t + h);
    const DesiredAttitude m = Signal::at(t - h);
    // w = vee(R^T R'), w' by central difference of w.
    const Vec3 w_fd = math::vee(d.R_ned_from_desired.transpose() *
                                (p.R_ned_from_desired - m.R_ned_from_desired) / (2.0 * h));
    EXPECT_LT((w_fd - d.angular_velocity_desired_radps).norm(), 1e-8) << t;
    const Vec3 a_fd = (p.angular_velocity_desired_radps - m.angular_velocity_desired_radps) / (2.0 * h);
    EXPECT_LT((a_fd - d.angular_acceleration_desired_radps2).norm(), 1e-7) << t;
  }
}

TEST(DesiredAttitude, DegenerateForceKeepsTheFallbackAxis) {
  ThrustVectorDerivatives f;  // zero force: free fall
  const Vec3 fallback = Vec3(0.1, 0.0, 1.0).normalized();
  const DesiredAttitude d = desired_attitude_from_thrust(f, 0.0, 0.0, 0.0, fallback);
  EXPECT_TRUE(d.degenerate);
  EXPECT_LT((d.R_ned_from_desired.col(2) - fallback).norm(), 1e-15);
  EXPECT_TRUE(d.angular_velocity_desired_radps.allFinite());
}

TEST(DesiredAttitude, BodyZAlongTheHeadingSideAxisUsesTheOtherBranch) {
  // Force along -y_c (90 deg roll towards the heading's right): y_c x z_d = 0.
  ThrustVectorDerivatives f;
  f.force_ned_N = Vec3(0.0, -5.0, 0.0);  // z_d = +y
  f.force_rate_ned_Nps = Vec3(0.3, 0.0, 0.2);
  const DesiredAttitude d = desired_attitude_from_thrust(f, 0.0, 0.0, 0.0, Vec3::UnitZ());
  EXPECT_LT((d.R_ned_from_desired.col(2) - Vec3::UnitY()).norm(), 1e-15);
  EXPECT_NEAR(d.R_ned_from_desired.determinant(), 1.0, 1e-14);
  EXPECT_NEAR(d.R_ned_from_desired.col(0).dot(Vec3::UnitX()), 1.0, 1e-14);  // x_d stays on the heading
  EXPECT_TRUE(d.angular_velocity_desired_radps.allFinite());
  EXPECT_TRUE(d.angular_acceleration_desired_radps2.allFinite());
}

}  // namespace
}  // namespace tf::control
