// Whole-plant motion against closed-form results: free fall, hover equilibrium,
// torque-free rotation (conserved momentum and energy), SO(3) over long runs.
#include <gtest/gtest.h>

#include <cmath>

#include "test_vehicles.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/dynamics/plant.hpp"
#include "tf/math/so3.hpp"

namespace tf::dynamics {
namespace {

constexpr RotorSpeeds kRotorsOff{0.0, 0.0, 0.0, 0.0};

PlantOptions rotors_off_options() {
  PlantOptions o;
  o.initial_rotor_speed_radps = kRotorsOff;
  return o;
}

TEST(RigidBodyMotion, FreeFallIsAnalytic) {
  RigidBodyState x0 = test::at_altitude(1000.0);
  x0.velocity_ned_mps = Eigen::Vector3d(1.0, 2.0, -3.0);
  x0.R_ned_from_body = tf::math::rotation_from_euler_zyx(Eigen::Vector3d(0.1, 0.2, 0.3));
  const VehicleParams v = test::bare_vehicle();
  Plant plant(v, x0, rotors_off_options());
  const double g = v.gravity_mps2;
  for (int k = 1; k <= 500; ++k) {
    plant.step(0.01, kRotorsOff, DisturbanceInput{});
    const double t = plant.time_s();
    const Eigen::Vector3d p =
        x0.position_ned_m + x0.velocity_ned_mps * t + Eigen::Vector3d(0, 0, 0.5 * g * t * t);
    const Eigen::Vector3d vel = x0.velocity_ned_mps + Eigen::Vector3d(0, 0, g * t);
    ASSERT_LT((plant.state().position_ned_m - p).norm(), 1e-9) << "t = " << t;
    ASSERT_LT((plant.state().velocity_ned_mps - vel).norm(), 1e-10) << "t = " << t;
  }
  EXPECT_NEAR(plant.time_s(), 5.0, 1e-12);
  EXPECT_LT((plant.state().R_ned_from_body - x0.R_ned_from_body).norm(), 1e-14);
  EXPECT_FALSE(plant.on_ground());
  // Free fall: the accelerometer reads zero.
  EXPECT_LT(plant.specific_force_body_mps2().norm(), 1e-12);
}

TEST(RigidBodyMotion, HoverFromInverseMixerIsAnExactEquilibrium) {
  // Drag and motor lag on: at rest in still air they contribute nothing.
  const VehicleParams v = presets::airsim_quad();
  RigidBodyState x0 = test::at_altitude(10.0);
  x0.R_ned_from_body = tf::math::rotation_from_euler_zyx(Eigen::Vector3d(0.0, 0.0, 0.7));
  ThrustTorque hover;
  hover.thrust_N = v.mass_kg * v.gravity_mps2;
  const RotorSpeeds speeds = Mixer(v).rotor_speeds(hover, v.rotor.min_speed_radps, v.rotor.max_speed_radps);
  PlantOptions options;
  options.initial_rotor_speed_radps = speeds;
  Plant plant(v, x0, options);
  for (int k = 0; k < 1000; ++k) plant.step(0.01, speeds, DisturbanceInput{});
  EXPECT_NEAR(plant.time_s(), 10.0, 1e-10);
  EXPECT_LT((plant.state().position_ned_m - x0.position_ned_m).norm(), 1e-12);
  EXPECT_LT(plant.state().velocity_ned_mps.norm(), 1e-12);
  EXPECT_LT(plant.state().angular_velocity_body_radps.norm(), 1e-12);
  EXPECT_LT((plant.state().R_ned_from_body - x0.R_ned_from_body).norm(), 1e-12);
  // The accelerometer of a hovering vehicle reads -T/m along body z.
  EXPECT_LT((plant.specific_force_body_mps2() - Eigen::Vector3d(0, 0, -v.gravity_mps2)).norm(), 1e-12);
}

/// A free rigid body: no gravity, no rotors, no drag, asymmetric (non-diagonal) inertia.
VehicleParams free_body() {
  VehicleParams v = test::bare_vehicle();
  v.gravity_mps2 = 0.0;
  // clang-format off
  v.inertia_kgm2 << 1.469e-2, 1.0e-3,  -5.0e-4,
                    1.0e-3,   1.686e-2, 2.0e-4,
                    -5.0e-4,  2.0e-4,   3.093e-2;
  // clang-format on
  return v;
}

TEST(RigidBodyMotion, TorqueFreeBodyConservesAngularMomentumAndEnergy) {
  const VehicleParams v = free_body();
  RigidBodyState x0 = test::at_altitude(100.0);
  // Near the intermediate axis, so the body tumbles: a demanding test of R and w together.
  x0.angular_velocity_body_radps = Eigen::Vector3d(0.3, 2.0, 0.4);
  Plant plant(v, x0, rotors_off_options());
  const Eigen::Matrix3d& J = v.inertia_kgm2;
  const Eigen::Vector3d L0 = x0.R_ned_from_body * J * x0.angular_velocity_body_radps;
  const double E0 = 0.5 * x0.angular_velocity_body_radps.dot(J * x0.angular_velocity_body_radps);
  double max_L_error = 0.0, max_E_error = 0.0, min_wy = 10.0;
  for (int k = 0; k < 10000; ++k) {  // 100 s at a 10 ms control period, 1 kHz physics
    plant.step(0.01, kRotorsOff, DisturbanceInput{});
    const RigidBodyState& x = plant.state();
    const Eigen::Vector3d L = x.R_ned_from_body * J * x.angular_velocity_body_radps;
    const double E = 0.5 * x.angular_velocity_body_radps.dot(J * x.angular_velocity_body_radps);
    max_L_error = std::max(max_L_error, (L - L0).norm() / L0.norm());
    max_E_error = std::max(max_E_error, std::abs(E - E0) / E0);
    min_wy = std::min(min_wy, x.angular_velocity_body_radps.y());
  }
  EXPECT_NEAR(plant.time_s(), 100.0, 1e-9);
  EXPECT_LT(min_wy, 0.0) << "the body should have flipped about its intermediate axis";
  EXPECT_LT(max_L_error, 1e-9);
  EXPECT_LT(max_E_error, 1e-9);
  RecordProperty("max_relative_momentum_error", ::testing::PrintToString(max_L_error));
  RecordProperty("max_relative_energy_error", ::testing::PrintToString(max_E_error));
}

TEST(RigidBodyMotion, AttitudeStaysOnSO3OverAMillionSteps) {
  const VehicleParams v = free_body();
  RigidBodyState x0 = test::at_altitude(100.0);
  x0.angular_velocity_body_radps = Eigen::Vector3d(4.0, -3.0, 6.0);
  Plant plant(v, x0, rotors_off_options());
  double max_error = 0.0;
  for (int k = 0; k < 100000; ++k) {  // 1000 s, 1e6 physics steps, varying torques
    DisturbanceInput d;
    const double t = plant.time_s();
    d.torque_body_Nm = 0.02 * Eigen::Vector3d(std::sin(1.3 * t), std::cos(0.7 * t), std::sin(2.1 * t + 1.0));
    plant.step(0.01, kRotorsOff, d);
    if (k % 100 == 0)
      max_error = std::max(max_error, test::orthonormality_error(plant.state().R_ned_from_body));
  }
  EXPECT_EQ(plant.physics_step_count(), 1000000u);
  max_error = std::max(max_error, test::orthonormality_error(plant.state().R_ned_from_body));
  EXPECT_LT(max_error, 1e-12);
  EXPECT_NEAR(plant.state().R_ned_from_body.determinant(), 1.0, 1e-12);
  RecordProperty("max_orthonormality_error", ::testing::PrintToString(max_error));
}

TEST(RigidBodyMotion, ControlPeriodIsSplitIntoEqualPhysicsSteps) {
  const VehicleParams v = test::bare_vehicle();
  Plant plant(v, test::at_altitude(50.0), rotors_off_options());
  plant.step(0.02, kRotorsOff, DisturbanceInput{});
  EXPECT_EQ(plant.physics_step_count(), 20u);
  plant.step(0.0025, kRotorsOff, DisturbanceInput{});  // 3 steps of 0.8333 ms
  EXPECT_EQ(plant.physics_step_count(), 23u);
  plant.step(0.0004, kRotorsOff, DisturbanceInput{});  // shorter than one physics step
  EXPECT_EQ(plant.physics_step_count(), 24u);
  EXPECT_NEAR(plant.time_s(), 0.0229, 1e-15);
}

TEST(RigidBodyMotion, RejectsInvalidInputs) {
  const VehicleParams v = test::bare_vehicle();
  Plant plant(v, test::at_altitude(50.0), rotors_off_options());
  EXPECT_THROW(plant.step(0.0, kRotorsOff, DisturbanceInput{}), std::invalid_argument);
  EXPECT_THROW(plant.step(0.01, RotorSpeeds{0.0, std::nan(""), 0.0, 0.0}, DisturbanceInput{}),
               std::invalid_argument);
  DisturbanceInput bad;
  bad.thrust_ratio = -1.0;
  EXPECT_THROW(plant.step(0.01, kRotorsOff, bad), std::invalid_argument);
  PlantOptions slow;
  slow.physics_step_max_s = 2e-3;  // below 1 kHz
  EXPECT_THROW(Plant(v, test::at_altitude(1.0), slow), std::invalid_argument);
  RigidBodyState not_a_rotation = test::at_altitude(1.0);
  not_a_rotation.R_ned_from_body(0, 0) = 2.0;
  EXPECT_THROW(Plant(v, not_a_rotation), std::invalid_argument);
}

}  // namespace
}  // namespace tf::dynamics
