// RKMK4 (rkmk4.hpp) on the full plant vector field: observed order of convergence and
// exactness on a case with a closed-form attitude.
#include <gtest/gtest.h>

#include <cmath>

#include "test_vehicles.hpp"
#include "tf/dynamics/motor_lag.hpp"
#include "tf/dynamics/plant_model.hpp"
#include "tf/dynamics/rkmk4.hpp"
#include "tf/math/so3.hpp"

namespace tf::dynamics {
namespace {

struct Solution {
  RigidBodyState state;
  RotorSpeeds rotors;
};

/// Integrates the plant (drag, wind, ground effect, lumped disturbances and the exact
/// motor lag all active) for duration_s with n equal RKMK4 steps.
Solution integrate(const VehicleParams& v, int steps, double duration_s) {
  const Mixer mixer(v);
  const MassProperties mass = MassProperties::from(v.mass_kg, v.inertia_kgm2);
  RigidBodyState x;
  x.position_ned_m = Eigen::Vector3d(0.0, 0.0, -20.0);
  x.velocity_ned_mps = Eigen::Vector3d(2.0, -1.0, 0.5);
  x.R_ned_from_body = tf::math::rotation_from_euler_zyx(Eigen::Vector3d(0.3, -0.2, 0.8));
  x.angular_velocity_body_radps = Eigen::Vector3d(1.5, -2.0, 1.0);
  RotorSpeeds rotors{500.0, 560.0, 620.0, 680.0};
  const RotorSpeeds command{700.0, 520.0, 650.0, 450.0};  // some up, some down
  DisturbanceInput d;
  d.force_ned_N = Eigen::Vector3d(1.0, -0.5, 0.2);
  d.torque_body_Nm = Eigen::Vector3d(0.01, -0.02, 0.005);
  d.wind_velocity_ned_mps = Eigen::Vector3d(3.0, 1.0, 0.0);
  d.thrust_ratio = 1.05;
  const double h = duration_s / steps;
  for (int k = 0; k < steps; ++k) {
    const RotorSpeedNodes nodes = rotor_speed_nodes(v.rotor, rotors, command, h);
    x = rkmk4_step(x, h, [&](Rk4Node node, double, const RigidBodyState& s) {
      const RotorSpeeds& w = node == Rk4Node::kStart ? nodes.start_radps
                             : node == Rk4Node::kMid ? nodes.mid_radps
                                                     : nodes.end_radps;
      return plant_derivative(v, mixer, mass, s, w, d);
    });
    rotors = nodes.end_radps;
  }
  return {x, rotors};
}

double distance(const RigidBodyState& a, const RigidBodyState& b) {
  return (a.position_ned_m - b.position_ned_m).norm() + (a.velocity_ned_mps - b.velocity_ned_mps).norm() +
         tf::math::rotation_angle_between(a.R_ned_from_body, b.R_ned_from_body) +
         (a.angular_velocity_body_radps - b.angular_velocity_body_radps).norm();
}

TEST(Rkmk4, ObservedOrderIsFour) {
  VehicleParams v = presets::airsim_quad();
  v.rotor.time_constant_up_s = 0.04;  // resolved by all three step sizes
  v.rotor.time_constant_down_s = 0.06;
  const double duration_s = 1.0;
  const Solution coarse = integrate(v, 100, duration_s);  // h = 10 ms
  const Solution medium = integrate(v, 200, duration_s);  // h = 5 ms
  const Solution fine = integrate(v, 400, duration_s);    // h = 2.5 ms
  const double e_coarse = distance(coarse.state, medium.state);
  const double e_fine = distance(medium.state, fine.state);
  const double order = std::log2(e_coarse / e_fine);
  RecordProperty("observed_order", ::testing::PrintToString(order));
  RecordProperty("difference_coarse_medium", ::testing::PrintToString(e_coarse));
  RecordProperty("difference_medium_fine", ::testing::PrintToString(e_fine));
  EXPECT_GT(e_fine, 1e-11) << "errors must stay well above round-off for the estimate to mean anything";
  EXPECT_GE(order, 3.8) << "e(h)-e(h/2) = " << e_coarse << ", e(h/2)-e(h/4) = " << e_fine;
  EXPECT_LE(order, 4.2) << "e(h)-e(h/2) = " << e_coarse << ", e(h/2)-e(h/4) = " << e_fine;
  // The motor lag is integrated exactly: all three agree to round-off.
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(coarse.rotors[i], fine.rotors[i], 1e-9);
}

TEST(Rkmk4, SphericalBodyRotationIsExact) {
  // J = I and no torque: w is constant and R(t) = R0 exp(t hat(w)) exactly; every stage
  // of RKMK4 sees theta parallel to w, so the truncated dexp^-1 is exact too.
  const MassProperties mass = MassProperties::from(1.0, Eigen::Matrix3d::Identity());
  RigidBodyState x;
  x.R_ned_from_body = tf::math::rotation_from_euler_zyx(Eigen::Vector3d(0.4, 0.1, -1.2));
  const Eigen::Matrix3d R0 = x.R_ned_from_body;
  x.angular_velocity_body_radps = Eigen::Vector3d(3.0, -1.0, 2.0);
  const double h = 0.01;
  for (int k = 0; k < 1000; ++k) {
    x = rkmk4_step(x, h, [&](Rk4Node, double, const RigidBodyState& s) {
      return rigid_body_derivative(s, mass, 0.0, BodyWrench{});
    });
  }
  const Eigen::Matrix3d expected = R0 * tf::math::so3_exp(10.0 * Eigen::Vector3d(3.0, -1.0, 2.0));
  EXPECT_LT(tf::math::rotation_angle_between(x.R_ned_from_body, expected), 1e-12);
}

TEST(Rkmk4, ReorthonormalizeFixesRotationsAndShrinksDrift) {
  const Eigen::Matrix3d R = tf::math::rotation_from_euler_zyx(Eigen::Vector3d(0.5, -0.4, 2.0));
  EXPECT_LT((reorthonormalize(R) - R).norm(), 1e-15);
  Eigen::Matrix3d drifted = R;
  drifted(0, 1) += 1e-8;
  EXPECT_LT(test::orthonormality_error(reorthonormalize(drifted)), 1e-15);
}

}  // namespace
}  // namespace tf::dynamics
