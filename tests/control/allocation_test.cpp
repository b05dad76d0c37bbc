#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tf/control/allocation.hpp"
#include "tf/dynamics/presets.hpp"

namespace tf::control {
namespace {

using Vec3 = Eigen::Vector3d;

class AllocationTest : public ::testing::Test {
 protected:
  dynamics::VehicleParams vehicle = dynamics::presets::parrot_mini();
  dynamics::Mixer mixer{vehicle};
  PriorityAllocator allocator{mixer, vehicle.rotor.min_speed_radps, vehicle.rotor.max_speed_radps};

  void expect_within_limits(const AllocationResult& r) const {
    for (double w : r.rotor_speed_radps) {
      EXPECT_GE(w, vehicle.rotor.min_speed_radps - 1e-9);
      EXPECT_LE(w, vehicle.rotor.max_speed_radps + 1e-9);
    }
  }
};

TEST_F(AllocationTest, FeasibleCommandIsInvertedExactly) {
  dynamics::ThrustTorque cmd;
  cmd.thrust_N = 0.063 * 9.8;
  cmd.torque_body_Nm = Vec3(1e-3, -2e-3, 1e-4);
  const AllocationResult r = allocator.allocate(cmd);
  EXPECT_FALSE(r.saturated());
  EXPECT_NEAR(r.achieved.thrust_N, cmd.thrust_N, 1e-12);
  EXPECT_LT((r.achieved.torque_body_Nm - cmd.torque_body_Nm).norm(), 1e-12);
}

TEST_F(AllocationTest, ThrustIsClampedToTheRotorRange) {
  dynamics::ThrustTorque cmd;
  cmd.thrust_N = 10.0;
  const AllocationResult r = allocator.allocate(cmd);
  EXPECT_TRUE(r.thrust_clamped);
  EXPECT_NEAR(r.achieved.thrust_N, allocator.max_thrust_N(), 1e-9);
  cmd.thrust_N = 0.0;
  EXPECT_NEAR(allocator.allocate(cmd).achieved.thrust_N, allocator.min_thrust_N(), 1e-12);
}

TEST_F(AllocationTest, YawIsSacrificedFirst) {
  dynamics::ThrustTorque cmd;
  cmd.thrust_N = 0.063 * 9.8;
  cmd.torque_body_Nm = Vec3(2e-3, -1e-3, 0.05);  // yaw far beyond c_Q limits
  const AllocationResult r = allocator.allocate(cmd);
  EXPECT_DOUBLE_EQ(r.roll_pitch_scale, 1.0);
  EXPECT_LT(r.yaw_scale, 1.0);
  EXPECT_GT(r.yaw_scale, 0.0);
  EXPECT_NEAR(r.achieved.thrust_N, cmd.thrust_N, 1e-12);
  EXPECT_NEAR(r.achieved.torque_body_Nm.x(), 2e-3, 1e-12);
  EXPECT_NEAR(r.achieved.torque_body_Nm.y(), -1e-3, 1e-12);
  EXPECT_NEAR(r.achieved.torque_body_Nm.z(), r.yaw_scale * 0.05, 1e-12);
  expect_within_limits(r);
  // At least one rotor sits on a limit: the yaw got all the room there was.
  bool on_limit = false;
  for (double w : r.rotor_speed_radps) {
    on_limit |= std::abs(w - vehicle.rotor.max_speed_radps) < 1e-6 || std::abs(w - vehicle.rotor.min_speed_radps) < 1e-6;
  }
  EXPECT_TRUE(on_limit);
}

TEST_F(AllocationTest, RollPitchScaledKeepingDirectionAndCollective) {
  dynamics::ThrustTorque cmd;
  cmd.thrust_N = 0.063 * 9.8;
  cmd.torque_body_Nm = Vec3(0.3, 0.2, 0.001);
  const AllocationResult r = allocator.allocate(cmd);
  EXPECT_LT(r.roll_pitch_scale, 1.0);
  EXPECT_GE(r.yaw_scale, 0.0);
  EXPECT_LE(r.yaw_scale, 1.0);
  EXPECT_NEAR(r.achieved.thrust_N, cmd.thrust_N, 1e-12);
  EXPECT_NEAR(r.achieved.torque_body_Nm.x() / r.achieved.torque_body_Nm.y(), 1.5, 1e-9);
  expect_within_limits(r);
}

TEST_F(AllocationTest, RandomCommandsNeverExceedLimitsAndKeepPriorities) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> thrust(-0.5, 2.0);
  std::uniform_real_distribution<double> torque(-0.05, 0.05);
  for (int k = 0; k < 2000; ++k) {
    dynamics::ThrustTorque cmd;
    cmd.thrust_N = thrust(rng);
    cmd.torque_body_Nm = Vec3(torque(rng), torque(rng), 0.1 * torque(rng));
    const AllocationResult r = allocator.allocate(cmd);
    expect_within_limits(r);
    const double expected_thrust = std::clamp(cmd.thrust_N, allocator.min_thrust_N(), allocator.max_thrust_N());
    EXPECT_NEAR(r.achieved.thrust_N, expected_thrust, 1e-9);
    EXPECT_LT((r.achieved.torque_body_Nm.head<2>() - r.roll_pitch_scale * cmd.torque_body_Nm.head<2>()).norm(), 1e-9);
    EXPECT_NEAR(r.achieved.torque_body_Nm.z(), r.yaw_scale * cmd.torque_body_Nm.z(), 1e-9);
    if (r.roll_pitch_scale < 1.0) {
      // Roll/pitch only give way when nothing more fits: 1e-6 more roll/pitch (with
      // zero yaw) would push a rotor out of its range.
      dynamics::ThrustTorque more;
      more.thrust_N = expected_thrust;
      more.torque_body_Nm << (r.roll_pitch_scale + 1e-6) * cmd.torque_body_Nm.head<2>(), 0.0;
      const dynamics::RotorSpeedsSquared w2 = mixer.speeds_squared(more);
      const double lo = vehicle.rotor.min_speed_radps * vehicle.rotor.min_speed_radps;
      const double hi = vehicle.rotor.max_speed_radps * vehicle.rotor.max_speed_radps;
      bool outside = false;
      for (double v : w2) outside |= v < lo || v > hi;
      EXPECT_TRUE(outside) << "T " << cmd.thrust_N << " tau " << cmd.torque_body_Nm.transpose();
    }
  }
}

}  // namespace
}  // namespace tf::control
