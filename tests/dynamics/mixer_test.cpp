// Mixer (2.4): entries, inverse, and an independent rotor-by-rotor wrench sum.
#include "tf/dynamics/mixer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "tf/dynamics/presets.hpp"

namespace tf::dynamics {
namespace {

constexpr double c_T = 2.0e-6;
constexpr double c_Q = 3.0e-8;
constexpr double l = 0.25;

TEST(Mixer, MatrixIsThesisEquation2_4) {
  const Eigen::Matrix4d M = Mixer(c_T, c_Q, l).matrix();
  Eigen::Matrix4d expected;
  // clang-format off
  expected << c_T,      c_T,      c_T,      c_T,
              -c_T * l, c_T * l,  c_T * l,  -c_T * l,
              c_T * l,  -c_T * l, c_T * l,  -c_T * l,
              c_Q,      c_Q,      -c_Q,     -c_Q;
  // clang-format on
  EXPECT_TRUE(M.isApprox(expected, 1e-15));
}

TEST(Mixer, InverseMatrixInvertsExactly) {
  const Mixer mixer(c_T, c_Q, l);
  const Eigen::Matrix4d product = mixer.matrix() * mixer.inverse_matrix();
  EXPECT_LT((product - Eigen::Matrix4d::Identity()).norm(), 1e-12);
  EXPECT_LT((mixer.inverse_matrix() - mixer.matrix().inverse()).norm() / mixer.inverse_matrix().norm(),
            1e-12);
}

TEST(Mixer, ForwardMatchesIndependentRotorSum) {
  // Rotor positions (FRD) and spins from docs/conventions.md; each rotor pushes along
  // body -z with c_T w^2 and reacts on the body about +z (FRD) if it spins CCW seen from
  // above (its angular velocity points up, -z), i.e. yaw sign +1 for CCW.
  const Eigen::Vector3d position[4] = {{l, l, 0}, {-l, -l, 0}, {l, -l, 0}, {-l, l, 0}};
  const double ccw_from_above[4] = {1.0, 1.0, -1.0, -1.0};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> speed(0.0, 900.0);
  const Mixer mixer(c_T, c_Q, l);
  for (int trial = 0; trial < 100; ++trial) {
    RotorSpeeds w{speed(rng), speed(rng), speed(rng), speed(rng)};
    double thrust = 0.0;
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i) {
      const double w2 = w[static_cast<std::size_t>(i)] * w[static_cast<std::size_t>(i)];
      const Eigen::Vector3d force_body(0.0, 0.0, -c_T * w2);
      thrust += c_T * w2;
      torque += position[i].cross(force_body) + Eigen::Vector3d(0.0, 0.0, ccw_from_above[i] * c_Q * w2);
    }
    const ThrustTorque tt = mixer.thrust_torque(w);
    EXPECT_NEAR(tt.thrust_N, thrust, 1e-12 * thrust);
    EXPECT_LT((tt.torque_body_Nm - torque).norm(), 1e-12 * (1.0 + torque.norm()));
  }
}

TEST(Mixer, RoundTripSpeedsWrenchSpeeds) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> speed(100.0, 900.0);
  const Mixer mixer(c_T, c_Q, l);
  for (int trial = 0; trial < 100; ++trial) {
    const RotorSpeeds w{speed(rng), speed(rng), speed(rng), speed(rng)};
    const RotorSpeeds back = mixer.rotor_speeds(mixer.thrust_torque(w), 0.0, 1e4);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(back[i], w[i], 1e-9 * w[i]);
  }
}

TEST(Mixer, RoundTripWrenchSpeedsWrench) {
  const Mixer mixer(c_T, c_Q, l);
  ThrustTorque wrench;
  wrench.thrust_N = 4.0;
  wrench.torque_body_Nm = Eigen::Vector3d(0.05, -0.08, 0.004);
  const ThrustTorque back = mixer.thrust_torque_from_squared(mixer.speeds_squared(wrench));
  EXPECT_NEAR(back.thrust_N, wrench.thrust_N, 1e-14);
  EXPECT_LT((back.torque_body_Nm - wrench.torque_body_Nm).norm(), 1e-15);
}

TEST(Mixer, InfeasibleWrenchIsClampedNotNaN) {
  const Mixer mixer(c_T, c_Q, l);
  ThrustTorque wrench;
  wrench.thrust_N = 0.1;
  wrench.torque_body_Nm = Eigen::Vector3d(5.0, 0.0, 0.0);  // needs negative w^2 on two rotors
  const RotorSpeedsSquared w2 = mixer.speeds_squared(wrench);
  EXPECT_LT(w2[0], 0.0);
  const RotorSpeeds w = mixer.rotor_speeds(wrench, 10.0, 800.0);
  for (double s : w) {
    EXPECT_GE(s, 10.0);
    EXPECT_LE(s, 800.0);
  }
  EXPECT_EQ(w[0], 10.0);
  EXPECT_EQ(w[1], 800.0);
}

TEST(Mixer, HoverSpeedsBalanceWeight) {
  const VehicleParams v = presets::airsim_quad();
  const ThrustTorque tt = Mixer(v).thrust_torque(hover_rotor_speeds(v, v.mass_kg));
  EXPECT_NEAR(tt.thrust_N, v.mass_kg * v.gravity_mps2, 1e-12);
  EXPECT_LT(tt.torque_body_Nm.norm(), 1e-15);
}

TEST(Mixer, RejectsNonPositiveCoefficients) {
  EXPECT_THROW(Mixer(0.0, c_Q, l), std::invalid_argument);
  EXPECT_THROW(Mixer(c_T, -c_Q, l), std::invalid_argument);
  EXPECT_THROW(Mixer(c_T, c_Q, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace tf::dynamics
