// The controller's handling of trustfly/reference/setpoint without DDS: every refusal
// counted under its reason, the last valid reference kept, position held when there is
// none, the failsafe after a stream of refusals, and valid streams passed through exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "tf/bridge/reference.hpp"
#include "tf/sim/external_reference.hpp"

namespace tf::sim {
namespace {

using control::SetpointReject;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPeriod_s = 0.01;
constexpr std::uint32_t kVehicle = 1;

trustfly_ReferenceSetpoint setpoint(std::uint64_t step, double x_m, double z_m = -2.0) {
  trajectory::ReferencePoint r;
  r.position_ned_m = Eigen::Vector3d(x_m, 0.0, z_m);
  return bridge::to_message(bridge::Stamp{kVehicle, step, kPeriod_s * static_cast<double>(step), 0}, r);
}

dynamics::RigidBodyState state_at(double x_m, double z_m) {
  dynamics::RigidBodyState s;
  s.position_ned_m = Eigen::Vector3d(x_m, 0.0, z_m);
  return s;
}

struct Fixture : ::testing::Test {
  ExternalReference external{control::ReferenceEnvelopeParams{}, kVehicle, kPeriod_s};
  trajectory::ReferencePoint flown = hover_point();  // what the controller flew last (the scenario's hover)
  static trajectory::ReferencePoint hover_point() {
    trajectory::ReferencePoint r;
    r.position_ned_m = Eigen::Vector3d(0.0, 0.0, -2.0);
    return r;
  }
  SetpointReject offer(const trustfly_ReferenceSetpoint& m, std::uint64_t step) {
    return external.offer(bridge::received_setpoint(m), step, kPeriod_s * static_cast<double>(step), flown).reason;
  }
};

TEST_F(Fixture, NoSetpointMeansTheScenarioTrajectory) {
  EXPECT_FALSE(external.active());
  EXPECT_EQ(external.reference(0.0, state_at(0, -2)), nullptr);
}

TEST_F(Fixture, AValidStreamPassesThroughBitForBit) {
  for (std::uint64_t k = 0; k < 50; ++k) {
    const auto m = setpoint(k, 0.01 * static_cast<double>(k));
    ASSERT_EQ(offer(m, k), SetpointReject::kNone);
    const trajectory::ReferencePoint* r = external.reference(kPeriod_s * static_cast<double>(k), state_at(0, -2));
    ASSERT_NE(r, nullptr);
    const trajectory::ReferencePoint expected = bridge::reference_point(m);
    ASSERT_EQ(r->position_ned_m, expected.position_ned_m);
    ASSERT_EQ(r->velocity_ned_mps, expected.velocity_ned_mps);
    flown = *r;
  }
  EXPECT_EQ(external.counters().accepted, 50u);
  EXPECT_EQ(external.counters().rejected, 0u);
  EXPECT_EQ(external.counters().shaped, 0u);
}

TEST_F(Fixture, EveryAttackIsRefusedUnderItsReason) {
  ASSERT_EQ(offer(setpoint(1000, 0.0), 1000), SetpointReject::kNone);
  struct Attack {
    const char* name;
    trustfly_ReferenceSetpoint m;
    SetpointReject reason;
  };
  auto with = [](auto spoil) {
    auto m = setpoint(1002, 0.0);
    spoil(m);
    return m;
  };
  const Attack attacks[] = {
      {"NaN position", with([](auto& m) { m.position_ned_m[0] = kNaN; }), SetpointReject::kNotFinite},
      {"Inf acceleration", with([](auto& m) { m.acceleration_ned_mps2[2] = kInf; }), SetpointReject::kNotFinite},
      {"NaN quaternion", with([](auto& m) { m.q_ned_from_desired_wxyz[0] = kNaN; }), SetpointReject::kNotFinite},
      {"NaN thrust", with([](auto& m) { m.thrust_N = kNaN; }), SetpointReject::kNotFinite},
      {"NaN stamp time", with([](auto& m) { m.sim_time_s = kNaN; }), SetpointReject::kNotFinite},
      {"10^6 m away", with([](auto& m) { m.position_ned_m[0] = 1e6; }), SetpointReject::kOutsideVolume},
      {"underground", with([](auto& m) { m.position_ned_m[2] = 3.0; }), SetpointReject::kOutsideVolume},
      {"wrong vehicle", with([](auto& m) { m.vehicle_id = 2; }), SetpointReject::kWrongVehicle},
      {"unknown mode", with([](auto& m) {
         const std::int32_t out_of_range = 77;  // what a foreign writer's bytes can say
         std::memcpy(&m.mode, &out_of_range, sizeof m.mode);
       }),
       SetpointReject::kUnknownMode},
      {"failsafe mode", with([](auto& m) { m.mode = trustfly_CONTROL_MODE_FAILSAFE_LEVEL; }),
       SetpointReject::kUnknownMode},
      {"stale step", with([](auto& m) { m.step = 1; }), SetpointReject::kStale},
      {"step from the future", with([](auto& m) { m.step = 1002 + 1000; }), SetpointReject::kStale},
      {"replayed older step", with([](auto& m) { m.step = 999; }), SetpointReject::kOutOfOrder},
      {"speed", with([](auto& m) { m.velocity_ned_mps[0] = 50.0; }), SetpointReject::kSpeed},
      {"yaw rate", with([](auto& m) { m.yaw_rate_radps = 30.0; }), SetpointReject::kYawRate},
      {"attitude, zero quaternion", with([](auto& m) {
         m.mode = trustfly_CONTROL_MODE_ATTITUDE;
         for (double& q : m.q_ned_from_desired_wxyz) q = 0.0;
       }),
       SetpointReject::kBadQuaternion},
      {"attitude, upside down", with([](auto& m) {
         m.mode = trustfly_CONTROL_MODE_ATTITUDE;
         m.q_ned_from_desired_wxyz[0] = 0.0;
         m.q_ned_from_desired_wxyz[1] = 1.0;
       }),
       SetpointReject::kTilt},
      {"attitude, huge thrust", with([](auto& m) {
         m.mode = trustfly_CONTROL_MODE_ATTITUDE;
         m.thrust_N = 1e4;
       }),
       SetpointReject::kThrust},
  };
  std::array<std::uint32_t, control::kSetpointRejectCount> expected{};
  for (const auto& a : attacks) {
    EXPECT_EQ(offer(a.m, 1002), a.reason) << a.name;
    ++expected[static_cast<std::size_t>(a.reason)];
    // The last valid reference is still flown, unchanged.
    const trajectory::ReferencePoint* r = external.reference(10.02, state_at(0, -2));
    ASSERT_NE(r, nullptr);
    EXPECT_EQ(r->position_ned_m, Eigen::Vector3d(0, 0, -2)) << a.name;
    EXPECT_TRUE(r->position_ned_m.allFinite());
  }
  EXPECT_EQ(external.counters().rejected, std::size(attacks));
  EXPECT_EQ(external.counters().by_reason, expected);
  EXPECT_EQ(external.counters().accepted, 1u);
  EXPECT_STREQ(external.counters().last_reason.data(), "thrust: thrust_N 1e+04 > 20");
}

TEST_F(Fixture, WithoutAValidSetpointTheVehicleHoldsWhereItWas) {
  auto m = setpoint(5, 0.0);
  m.position_ned_m[1] = kNaN;
  EXPECT_EQ(offer(m, 5), SetpointReject::kNotFinite);
  EXPECT_TRUE(external.active());
  const trajectory::ReferencePoint* r = external.reference(0.05, state_at(1.5, -3.0));
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->position_ned_m, Eigen::Vector3d(1.5, 0.0, -3.0));
  EXPECT_EQ(r->velocity_ned_mps, Eigen::Vector3d::Zero());
  // Held there, not moved with the vehicle.
  EXPECT_EQ(external.reference(0.06, state_at(1.7, -3.0))->position_ned_m, Eigen::Vector3d(1.5, 0.0, -3.0));
}

TEST_F(Fixture, AnotherVehiclesSetpointDoesNotTakeOver) {
  auto m = setpoint(5, 0.0);
  m.vehicle_id = 7;
  EXPECT_EQ(offer(m, 5), SetpointReject::kWrongVehicle);
  EXPECT_FALSE(external.active());
  EXPECT_EQ(external.reference(0.05, state_at(0, -2)), nullptr);
}

TEST_F(Fixture, AStreamOfRefusedSetpointsEndsInTheFailsafeAndValidOnesEndIt) {
  const control::ReferenceEnvelopeParams envelope;
  ASSERT_EQ(offer(setpoint(0, 0.0), 0), SetpointReject::kNone);
  std::uint64_t k = 1;
  for (; k < 1000 && !external.failsafe_active(); ++k) {
    ASSERT_EQ(offer(setpoint(k, kNaN), k), SetpointReject::kNotFinite);
    external.reference(kPeriod_s * static_cast<double>(k), state_at(0, -2));
  }
  ASSERT_TRUE(external.failsafe_active());
  // From the first refusal (step 1) to the one that started it: reject_failsafe_s.
  const double refusing_s = kPeriod_s * static_cast<double>(k - 2);
  EXPECT_GE(refusing_s, envelope.reject_failsafe_s - 1e-9);
  EXPECT_LE(refusing_s, envelope.reject_failsafe_s + kPeriod_s + 1e-9);
  const double t = kPeriod_s * static_cast<double>(k - 1);
  EXPECT_EQ(external.reference(t, state_at(0, -2))->mode, trajectory::ReferenceMode::kAttitude) << "level first";
  EXPECT_EQ(external.failsafe_phase(t), control::FailsafePhase::kLevel);
  // Valid setpoints for the recovery time end it.
  const control::FailsafeParams failsafe;
  const std::uint64_t valid_from = k;
  for (; kPeriod_s * static_cast<double>(k - valid_from) < failsafe.recovery_s + 2 * kPeriod_s; ++k) {
    ASSERT_EQ(offer(setpoint(k, 0.2), k), SetpointReject::kNone);
    external.reference(kPeriod_s * static_cast<double>(k), state_at(0, -2));
  }
  EXPECT_FALSE(external.failsafe_active());
}

TEST_F(Fixture, AValidJumpIsApproachedNotStepped) {
  ASSERT_EQ(offer(setpoint(0, 0.0), 0), SetpointReject::kNone);
  flown = *external.reference(0.0, state_at(0, -2));
  ASSERT_EQ(offer(setpoint(1, 20.0), 1), SetpointReject::kNone);
  EXPECT_EQ(external.counters().shaped, 1u);
  const control::ReferenceEnvelopeParams envelope;
  double x = 0.0;
  for (std::uint64_t k = 1; k < 100; ++k) {
    const trajectory::ReferencePoint* r = external.reference(kPeriod_s * static_cast<double>(k), state_at(0, -2));
    ASSERT_LE(r->position_ned_m.x() - x, envelope.approach_speed_mps * kPeriod_s + 1e-12) << "step " << k;
    x = r->position_ned_m.x();
  }
  EXPECT_LT(x, 1.0) << "one second in: still on its way";
}

}  // namespace
}  // namespace tf::sim
