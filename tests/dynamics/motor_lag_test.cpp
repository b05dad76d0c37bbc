// Motor lag: step responses with separate up/down time constants, limits.
#include "tf/dynamics/motor_lag.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_vehicles.hpp"
#include "tf/dynamics/plant.hpp"

namespace tf::dynamics {
namespace {

VehicleParams lagged_vehicle() {
  VehicleParams v = presets::airsim_quad();
  v.rotor.time_constant_up_s = 0.005;
  v.rotor.time_constant_down_s = 0.02;
  return v;
}

TEST(MotorLag, StepUpFollowsTauUpAndStepDownFollowsTauDown) {
  // The vehicle sits on the ground (thrust below weight), so only the rotors move.
  const VehicleParams v = lagged_vehicle();
  PlantOptions options;
  options.initial_rotor_speed_radps = RotorSpeeds{0.0, 0.0, 0.0, 0.0};
  Plant plant(v, test::at_altitude(0.0), options);
  ASSERT_TRUE(plant.on_ground());
  const double high = 400.0, low = 100.0;
  const RotorSpeeds up{high, high, high, high};
  for (int k = 1; k <= 50; ++k) {  // 50 ms = 10 tau_up
    plant.step(0.001, up, DisturbanceInput{});
    const double t = plant.time_s();
    const double expected = high * (1.0 - std::exp(-t / v.rotor.time_constant_up_s));
    ASSERT_NEAR(plant.rotor_speed_radps()[0], expected, 1e-9 * high) << "t = " << t;
  }
  const double start = plant.rotor_speed_radps()[2];
  const double t0 = plant.time_s();
  const RotorSpeeds down{low, low, low, low};
  for (int k = 1; k <= 100; ++k) {
    plant.step(0.001, down, DisturbanceInput{});
    const double t = plant.time_s() - t0;
    const double expected = low + (start - low) * std::exp(-t / v.rotor.time_constant_down_s);
    ASSERT_NEAR(plant.rotor_speed_radps()[2], expected, 1e-9 * high) << "t = " << t;
  }
  EXPECT_TRUE(plant.on_ground());
}

TEST(MotorLag, OneTimeConstantReaches63Percent) {
  const RotorParams r = lagged_vehicle().rotor;
  EXPECT_NEAR(lagged_rotor_speed_radps(0.0, 100.0, r.time_constant_up_s, r.time_constant_up_s),
              100.0 * (1.0 - std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(lagged_rotor_speed_radps(100.0, 0.0, r.time_constant_down_s, r.time_constant_down_s),
              100.0 * std::exp(-1.0), 1e-12);
  EXPECT_EQ(motor_time_constant_s(r, 10.0, 20.0), r.time_constant_up_s);
  EXPECT_EQ(motor_time_constant_s(r, 20.0, 10.0), r.time_constant_down_s);
}

TEST(MotorLag, ZeroTimeConstantIsInstantaneous) {
  RotorParams r = lagged_vehicle().rotor;
  r.time_constant_up_s = 0.0;
  const RotorSpeedNodes nodes =
      rotor_speed_nodes(r, RotorSpeeds{0, 0, 0, 0}, RotorSpeeds{300, 300, 300, 300}, 1e-3);
  EXPECT_EQ(nodes.start_radps[0], 300.0);  // the jump happens at t0+
  EXPECT_EQ(nodes.mid_radps[0], 300.0);
  EXPECT_EQ(nodes.end_radps[0], 300.0);
}

TEST(MotorLag, CommandsAreClampedToSpeedLimits) {
  VehicleParams v = lagged_vehicle();
  v.rotor.min_speed_radps = 50.0;
  PlantOptions options;
  options.initial_rotor_speed_radps = RotorSpeeds{50.0, 50.0, 50.0, 50.0};
  Plant plant(v, test::at_altitude(0.0), options);
  plant.step(0.01, RotorSpeeds{-10.0, 1e6, 60.0, 0.0}, DisturbanceInput{});
  const RotorSpeeds& cmd = plant.commanded_rotor_speed_radps();
  EXPECT_EQ(cmd[0], 50.0);
  EXPECT_EQ(cmd[1], v.rotor.max_speed_radps);
  EXPECT_EQ(cmd[2], 60.0);
  EXPECT_EQ(cmd[3], 50.0);
  for (double s : plant.rotor_speed_radps()) {
    EXPECT_GE(s, v.rotor.min_speed_radps);
    EXPECT_LE(s, v.rotor.max_speed_radps);
  }
}

}  // namespace
}  // namespace tf::dynamics
