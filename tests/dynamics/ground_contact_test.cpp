// Ground contact: resting before take-off, lift-off, no penetration, landing detection.
#include <gtest/gtest.h>

#include <cmath>

#include "test_vehicles.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/dynamics/plant.hpp"
#include "tf/math/so3.hpp"

namespace tf::dynamics {
namespace {

/// Equal rotor speeds giving thrust = factor * m g.
RotorSpeeds speeds_for_weight_fraction(const VehicleParams& v, double factor) {
  const double w =
      std::sqrt(factor * v.mass_kg * v.gravity_mps2 / (4.0 * v.rotor.thrust_coefficient_N_per_radps2));
  return {w, w, w, w};
}

TEST(GroundContact, RestsOnGroundWhileThrustIsBelowWeight) {
  const VehicleParams v = presets::airsim_quad();
  RigidBodyState x0 = test::at_altitude(0.0);
  x0.position_ned_m.x() = 3.0;
  x0.R_ned_from_body = tf::math::rotation_from_euler_zyx(Eigen::Vector3d(0.1, -0.05, 0.5));
  x0.angular_velocity_body_radps = Eigen::Vector3d(1.0, 0.0, 0.0);
  Plant plant(v, x0);
  EXPECT_TRUE(plant.on_ground());
  EXPECT_FALSE(plant.landed()) << "never airborne yet";
  // Resting attitude: level with the initial yaw; no motion.
  EXPECT_NEAR(tf::math::euler_zyx_from_rotation(plant.state().R_ned_from_body).z(), 0.5, 1e-12);
  EXPECT_NEAR(tf::math::euler_zyx_from_rotation(plant.state().R_ned_from_body).x(), 0.0, 1e-12);
  DisturbanceInput sideways;
  sideways.force_ned_N = Eigen::Vector3d(2.0, 0.0, 0.0);
  sideways.torque_body_Nm = Eigen::Vector3d(0.0, 0.1, 0.0);
  for (int k = 0; k < 200; ++k) {
    plant.step(0.01, speeds_for_weight_fraction(v, 0.95), sideways);
    ASSERT_TRUE(plant.on_ground());
    ASSERT_TRUE(plant.contact_events().empty());
  }
  EXPECT_EQ(plant.state().position_ned_m, Eigen::Vector3d(3.0, 0.0, 0.0));
  EXPECT_EQ(plant.state().velocity_ned_mps, Eigen::Vector3d::Zero());
  // The ground carries the weight: the accelerometer reads -g along body z.
  EXPECT_LT((plant.specific_force_body_mps2() - Eigen::Vector3d(0, 0, -v.gravity_mps2)).norm(), 1e-12);
}

TEST(GroundContact, TakesOffWhenThrustExceedsWeight) {
  const VehicleParams v = test::bare_vehicle();
  Plant plant(v, test::at_altitude(0.0));
  plant.step(0.01, speeds_for_weight_fraction(v, 1.2), DisturbanceInput{});
  ASSERT_EQ(plant.contact_events().size(), 1u);
  EXPECT_EQ(plant.contact_events()[0].kind, ContactEventKind::kTakeOff);
  EXPECT_EQ(plant.contact_events()[0].time_s, 0.0);
  EXPECT_FALSE(plant.on_ground());
  // No lag: z = -1/2 (0.2 g) t^2 from t = 0.
  const double a = 0.2 * v.gravity_mps2;
  EXPECT_NEAR(plant.state().position_ned_m.z(), -0.5 * a * 0.01 * 0.01, 1e-12);
}

TEST(GroundContact, DroppedVehicleNeverPenetratesAndReportsHardTouchdown) {
  const VehicleParams v = test::bare_vehicle();
  PlantOptions options;
  options.initial_rotor_speed_radps = RotorSpeeds{0, 0, 0, 0};
  Plant plant(v, test::at_altitude(2.0), options);
  bool touched = false;
  for (int k = 0; k < 300; ++k) {
    plant.step(0.005, RotorSpeeds{0, 0, 0, 0}, DisturbanceInput{});
    ASSERT_LE(plant.state().position_ned_m.z(), 0.0) << "t = " << plant.time_s();
    for (const ContactEvent& e : plant.contact_events()) {
      ASSERT_FALSE(touched) << "one touch-down only";
      touched = true;
      EXPECT_EQ(e.kind, ContactEventKind::kHardTouchdown);
      // Free fall from 2 m, reported at the end of the physics step that crossed z = 0.
      const double fall_time_s = std::sqrt(2.0 * 2.0 / v.gravity_mps2);
      EXPECT_GE(e.time_s, fall_time_s);
      EXPECT_LE(e.time_s, fall_time_s + 1e-3);
      EXPECT_NEAR(e.speed_mps, v.gravity_mps2 * e.time_s, 1e-9);
    }
  }
  EXPECT_TRUE(touched);
  EXPECT_TRUE(plant.on_ground());
  EXPECT_FALSE(plant.landed()) << "a hard touch-down is not a landing";
  EXPECT_EQ(plant.landing_count(), 0u);
  EXPECT_EQ(plant.state().position_ned_m.z(), 0.0);
  EXPECT_EQ(plant.state().velocity_ned_mps, Eigen::Vector3d::Zero());
}

TEST(GroundContact, SlowDescentIsALanding) {
  const VehicleParams v = test::bare_vehicle();
  Plant plant(v, test::at_altitude(1.0));  // starts airborne at hover speeds
  const double a = 0.02 * v.gravity_mps2;  // thrust 0.98 m g: constant descent acceleration
  const double expected_time_s = std::sqrt(2.0 * 1.0 / a);
  const double expected_speed_mps = a * expected_time_s;
  ASSERT_LT(expected_speed_mps, 1.0);
  int landings = 0;
  for (int k = 0; k < 400 && landings == 0; ++k) {
    plant.step(0.01, speeds_for_weight_fraction(v, 0.98), DisturbanceInput{});
    for (const ContactEvent& e : plant.contact_events()) {
      ++landings;
      EXPECT_EQ(e.kind, ContactEventKind::kLanding);
      EXPECT_NEAR(e.time_s, expected_time_s, 1.001e-3);  // within one physics step
      EXPECT_NEAR(e.speed_mps, expected_speed_mps, a * 1.001e-3);
    }
  }
  ASSERT_EQ(landings, 1);
  EXPECT_TRUE(plant.on_ground());
  EXPECT_TRUE(plant.landed());
  EXPECT_EQ(plant.landing_count(), 1u);

  // Rest on the ground, then take off again: no longer "landed".
  for (int k = 0; k < 10; ++k) plant.step(0.01, speeds_for_weight_fraction(v, 0.98), DisturbanceInput{});
  EXPECT_TRUE(plant.landed());
  plant.step(0.01, speeds_for_weight_fraction(v, 1.5), DisturbanceInput{});
  EXPECT_FALSE(plant.on_ground());
  EXPECT_FALSE(plant.landed());
  EXPECT_LT(plant.state().position_ned_m.z(), 0.0);
}

TEST(GroundContact, DownwardDisturbanceKeepsVehicleDown) {
  const VehicleParams v = test::bare_vehicle();
  Plant plant(v, test::at_altitude(0.0));
  DisturbanceInput push_down;
  push_down.force_ned_N = Eigen::Vector3d(0.0, 0.0, 0.3 * v.mass_kg * v.gravity_mps2);
  plant.step(0.1, speeds_for_weight_fraction(v, 1.2), push_down);  // 1.2 mg up vs 1.3 mg down
  EXPECT_TRUE(plant.on_ground());
  // Ground effect raises the thrust above the total: lift-off.
  push_down.thrust_ratio = 1.2;
  plant.step(0.1, speeds_for_weight_fraction(v, 1.2), push_down);  // 1.44 mg up
  EXPECT_FALSE(plant.on_ground());
}

TEST(GroundContact, FallFasterThanTheTouchdownSpeedIsACrash) {
  const VehicleParams v = test::bare_vehicle();
  PlantOptions options;
  options.initial_rotor_speed_radps = RotorSpeeds{0, 0, 0, 0};
  Plant plant(v, test::at_altitude(2.0), options);  // free fall from 2 m: 6.3 m/s at impact
  EXPECT_FALSE(plant.crash());
  for (int k = 0; k < 300; ++k) plant.step(0.005, RotorSpeeds{0, 0, 0, 0}, DisturbanceInput{});
  ASSERT_TRUE(plant.crash());
  const double fall_time_s = std::sqrt(2.0 * 2.0 / v.gravity_mps2);
  EXPECT_GE(plant.crash()->time_s, fall_time_s);
  EXPECT_LE(plant.crash()->time_s, fall_time_s + 1e-3);
  EXPECT_NEAR(plant.crash()->impact_speed_mps, v.gravity_mps2 * plant.crash()->time_s, 1e-9);
  EXPECT_EQ(plant.crash()->tilt_rad, 0.0);
  EXPECT_EQ(plant.state().position_ned_m.z(), 0.0) << "it still rests on the ground";
}

TEST(GroundContact, HardButSlowTouchdownIsNoCrash) {
  // 0.5 m of free fall: 3.1 m/s, above the landing speed (1 m/s); below a raised crash speed.
  const VehicleParams v = test::bare_vehicle();
  PlantOptions options;
  options.initial_rotor_speed_radps = RotorSpeeds{0, 0, 0, 0};
  options.ground_contact.touchdown_speed_max_mps = 4.0;
  Plant plant(v, test::at_altitude(0.5), options);
  for (int k = 0; k < 100; ++k) plant.step(0.005, RotorSpeeds{0, 0, 0, 0}, DisturbanceInput{});
  EXPECT_TRUE(plant.on_ground());
  EXPECT_FALSE(plant.landed());
  EXPECT_FALSE(plant.crash());
}

TEST(GroundContact, TouchingDownTiltedIsACrash) {
  // A slow sink (0.98 m g) with the body rolled 60 deg: the speed is fine, the attitude is not.
  const VehicleParams v = test::bare_vehicle();
  RigidBodyState x0 = test::at_altitude(0.05);
  x0.R_ned_from_body = tf::math::rotation_from_euler_zyx(Eigen::Vector3d(1.047, 0.0, 0.0));
  PlantOptions options;
  options.initial_rotor_speed_radps = RotorSpeeds{0, 0, 0, 0};
  Plant plant(v, x0, options);
  for (int k = 0; k < 100 && !plant.on_ground(); ++k) plant.step(0.005, RotorSpeeds{0, 0, 0, 0}, DisturbanceInput{});
  ASSERT_TRUE(plant.on_ground());
  ASSERT_TRUE(plant.crash());
  EXPECT_LT(plant.crash()->impact_speed_mps, 2.0);
  EXPECT_NEAR(plant.crash()->tilt_rad, 1.047, 0.02);
}

TEST(GroundContact, WithoutAGroundPlaneNothingTouchesDown) {
  const VehicleParams v = test::bare_vehicle();
  PlantOptions options;
  options.ground_contact.plane = false;
  options.initial_rotor_speed_radps = RotorSpeeds{0, 0, 0, 0};
  Plant plant(v, test::at_altitude(0.0), options);
  EXPECT_FALSE(plant.on_ground()) << "z = 0 is not the ground without a plane";
  for (int k = 0; k < 100; ++k) {
    plant.step(0.01, RotorSpeeds{0, 0, 0, 0}, DisturbanceInput{});
    ASSERT_TRUE(plant.contact_events().empty());
  }
  // Free fall for 1 s: z = g / 2.
  EXPECT_NEAR(plant.state().position_ned_m.z(), 0.5 * v.gravity_mps2, 1e-9);
  EXPECT_FALSE(plant.crash());
}

TEST(GroundContact, InvalidCrashParamsAreNamed) {
  GroundContactParams p;
  p.touchdown_speed_max_mps = 0.5;  // below the landing speed
  EXPECT_THROW(p.validate(), std::invalid_argument);
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ground_contact.touchdown_speed_max_mps"), std::string::npos);
  }
  p = GroundContactParams{};
  p.ground_tilt_max_rad = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(GroundContact, InvalidParamsAreNamed) {
  GroundContactParams p;
  p.landing_speed_max_mps = 0.0;
  try {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ground_contact.landing_speed_max_mps"), std::string::npos);
  }
}

}  // namespace
}  // namespace tf::dynamics
