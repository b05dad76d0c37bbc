// Scheduled mass and inertia changes (thesis 4.6.3).
#include "tf/dynamics/mass_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_vehicles.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/dynamics/plant.hpp"

namespace tf::dynamics {
namespace {

TEST(MassSchedule, ThesisHelixScheduleSwitchesAtTenAndTwentySeconds) {
  const VehicleParams v = presets::parrot_mini();
  PlantOptions options;
  options.mass_schedule = thesis_ch4_helix_mass_schedule();
  Plant plant(v, test::at_altitude(2.0), options);
  const Eigen::Matrix3d J1 = Eigen::Vector3d(0.0030, 0.0037, 0.0051).asDiagonal();
  const RotorSpeeds hover = hover_rotor_speeds(v, v.mass_kg);
  for (int k = 1; k <= 5000; ++k) {  // 25 s at the Parrot's 200 Hz
    plant.step(0.005, hover, DisturbanceInput{});
    const double t = plant.time_s();
    const bool inertia_changed = t > 10.0 - 1e-9;
    const bool mass_changed = t > 20.0 - 1e-9;
    ASSERT_EQ(plant.inertia_kgm2(), inertia_changed ? J1 : v.inertia_kgm2) << "t = " << t;
    ASSERT_EQ(plant.mass_kg(), mass_changed ? 0.093 : v.mass_kg) << "t = " << t;
  }
  // Nominal hover speeds no longer hold the heavier vehicle: it sinks after 20 s.
  EXPECT_GT(plant.state().position_ned_m.z(), -2.0 + 0.1);
}

TEST(MassSchedule, MassSwitchesAtTheExactTimeInsideAPhysicsStep) {
  const VehicleParams v = test::bare_vehicle();
  const double m1 = 1.1 * v.mass_kg;
  const double t_switch = 0.1234567;  // not on a physics or control step boundary
  PlantOptions options;
  options.mass_schedule = {MassPropertiesChange{t_switch, m1, std::nullopt}};
  Plant plant(v, test::at_altitude(10.0), options);  // hover speeds for the nominal mass
  const RotorSpeeds hover = hover_rotor_speeds(v, v.mass_kg);
  const double a = v.gravity_mps2 * (1.0 - v.mass_kg / m1);  // thrust fixed, mass up
  for (int k = 0; k < 50; ++k) {
    plant.step(0.01, hover, DisturbanceInput{});
    const double t = plant.time_s();
    const double dt = std::max(0.0, t - t_switch);
    ASSERT_NEAR(plant.state().position_ned_m.z(), -10.0 + 0.5 * a * dt * dt, 1e-12) << "t = " << t;
    ASSERT_NEAR(plant.state().velocity_ned_mps.z(), a * dt, 1e-12) << "t = " << t;
  }
}

TEST(MassSchedule, InertiaSwitchChangesAngularAcceleration) {
  // Constant roll torque about a principal axis (no gyroscopic coupling):
  // w_x = tau/Jx0 t_s + tau/Jx1 (t - t_s).
  VehicleParams v = test::bare_vehicle();
  v.gravity_mps2 = 0.0;
  Eigen::Matrix3d J1 = 2.0 * v.inertia_kgm2;
  const double t_switch = 0.0555;
  PlantOptions options;
  options.initial_rotor_speed_radps = RotorSpeeds{0, 0, 0, 0};
  options.mass_schedule = {MassPropertiesChange{t_switch, std::nullopt, J1}};
  Plant plant(v, test::at_altitude(10.0), options);
  DisturbanceInput d;
  d.torque_body_Nm = Eigen::Vector3d(0.01, 0.0, 0.0);
  for (int k = 0; k < 20; ++k) plant.step(0.01, RotorSpeeds{0, 0, 0, 0}, d);
  const double t = plant.time_s();
  const double expected = 0.01 / v.inertia_kgm2(0, 0) * t_switch + 0.01 / J1(0, 0) * (t - t_switch);
  EXPECT_NEAR(plant.state().angular_velocity_body_radps.x(), expected, 1e-12);
  EXPECT_EQ(plant.inertia_kgm2(), J1);
}

TEST(MassSchedule, ChangesAtTimeZeroApplyAtConstruction) {
  const VehicleParams v = test::bare_vehicle();
  PlantOptions options;
  options.mass_schedule = {MassPropertiesChange{0.0, 2.0, std::nullopt}};
  Plant plant(v, test::at_altitude(5.0), options);
  EXPECT_EQ(plant.mass_kg(), 2.0);
  // Default initial rotor speeds hover the scheduled mass.
  EXPECT_NEAR(plant.rotor_thrust_torque().thrust_N, 2.0 * v.gravity_mps2, 1e-12);
}

TEST(MassSchedule, ValidationNamesTheEntry) {
  MassPropertiesSchedule s = thesis_ch4_helix_mass_schedule();
  s[1].time_s = 5.0;  // before entry 0
  try {
    validate_mass_schedule(s);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mass_schedule[1].time_s", 0), 0u) << e.what();
  }
  MassPropertiesSchedule empty_entry = {MassPropertiesChange{1.0, std::nullopt, std::nullopt}};
  EXPECT_THROW(validate_mass_schedule(empty_entry), std::invalid_argument);
  MassPropertiesSchedule bad_mass = {MassPropertiesChange{1.0, -1.0, std::nullopt}};
  EXPECT_THROW(validate_mass_schedule(bad_mass), std::invalid_argument);
}

}  // namespace
}  // namespace tf::dynamics
