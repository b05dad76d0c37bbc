// What trustfly-learner and trustfly-controller accept from the wire (bridge::ReceivedInputs):
// every refusal reason on states and commands, with valid samples around it still
// accepted, the step jump of each mode, the resync after a genuine gap, and the report.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "sim_test_support.hpp"
#include "tf/bridge/messages.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/bridge/received_inputs.hpp"

namespace tf::sim {
namespace {
using namespace tf::bridge;

using R = InputReject;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint32_t kVehicle = 3;

struct Fixture {
  explicit Fixture(bool lockstep = false)
      : inputs(kVehicle, spec.control_period_s, spec.step_count(), spec.vehicle.rotor, lockstep) {}
  ScenarioSpec spec = test::load_shipped_scenario("hover");
  ReceivedInputs inputs;

  trustfly_VehicleState state(std::uint64_t step) const {
    dynamics::RigidBodyState s;
    s.position_ned_m = {1.0, -2.0, -3.0};
    s.velocity_ned_mps = {0.5, 0.0, -0.1};
    s.R_ned_from_body = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
    bridge::VehicleStateExtras extras;
    extras.mass_kg = spec.vehicle.mass_kg;
    extras.rotor_speed_radps = dynamics::hover_rotor_speeds(spec.vehicle, spec.vehicle.mass_kg);
    return bridge::to_message(stamp(step), s, extras);
  }
  trustfly_ActuatorCommand command(std::uint64_t step) const {
    bridge::ActuatorCommand c;
    c.rotor_speed_cmd_radps = dynamics::hover_rotor_speeds(spec.vehicle, spec.vehicle.mass_kg);
    c.thrust_torque.thrust_N = spec.vehicle.mass_kg * spec.vehicle.gravity_mps2;
    c.controller_id = "esn";
    return bridge::to_message(stamp(step), c);
  }
  bridge::Stamp stamp(std::uint64_t step) const {
    return {kVehicle, step, static_cast<double>(step) * spec.control_period_s, 0};
  }
};

TEST(ReceivedInputs, GenuineStreamsAreAccepted) {
  Fixture f;
  for (std::uint64_t k = 0; k < 50; ++k) {
    ASSERT_EQ(f.inputs.accept(f.state(k)), R::kNone) << k;
    ASSERT_EQ(f.inputs.accept(f.command(k)), R::kNone) << k;
  }
  // A command a step ahead of its state (the two arrive by different paths).
  EXPECT_EQ(f.inputs.accept(f.command(50)), R::kNone);
  EXPECT_EQ(f.inputs.refused(), 0u);
  char text[160];
  f.inputs.describe(text);
  EXPECT_STREQ(text, "");
}

TEST(ReceivedInputs, EveryBadStateIsRefusedWithItsReasonAndTheStreamGoesOn) {
  Fixture f;
  ASSERT_EQ(f.inputs.accept(f.state(10)), R::kNone);
  struct Case {
    const char* name;
    R expected;
    void (*spoil)(trustfly_VehicleState&);
  };
  const Case cases[] = {
      {"other vehicle", R::kWrongVehicle, [](auto& m) { m.vehicle_id = kVehicle + 1; }},
      {"NaN position", R::kNotFinite, [](auto& m) { m.position_ned_m[2] = kNaN; }},
      {"Inf rate", R::kNotFinite, [](auto& m) { m.angular_velocity_body_radps[0] = INFINITY; }},
      {"NaN mass", R::kNotFinite, [](auto& m) { m.mass_kg = kNaN; }},
      {"NaN time", R::kNotFinite, [](auto& m) { m.sim_time_s = kNaN; }},
      {"1e6 m away", R::kOutOfRange, [](auto& m) { m.position_ned_m[0] = 1e6; }},
      {"1e300 velocity", R::kOutOfRange, [](auto& m) { m.velocity_ned_mps[1] = 1e300; }},
      {"huge acceleration", R::kOutOfRange, [](auto& m) { m.acceleration_ned_mps2[2] = -1e5; }},
      {"spinning", R::kOutOfRange, [](auto& m) { m.angular_velocity_body_radps[2] = 500.0; }},
      {"not a rotation", R::kOutOfRange, [](auto& m) { m.R_ned_from_body_rowmajor[0] = 2.0; }},
      {"a reflection", R::kOutOfRange,
       [](auto& m) {
         for (int i = 0; i < 3; ++i) m.R_ned_from_body_rowmajor[i] = -m.R_ned_from_body_rowmajor[i];
       }},
      {"zero mass", R::kOutOfRange, [](auto& m) { m.mass_kg = 0.0; }},
      {"rotor too fast", R::kOutOfRange, [](auto& m) { m.rotor_speed_radps[3] = 1e6; }},
      {"rotor negative", R::kOutOfRange, [](auto& m) { m.rotor_speed_radps[1] = -10.0; }},
      {"time of another step", R::kStepTime, [](auto& m) { m.sim_time_s += 1.0; }},
      {"past the scenario", R::kStepTime,
       [](auto& m) {
         m.step = 1u << 30;
         m.sim_time_s = 0.002 * static_cast<double>(m.step);  // hover: 500 Hz, the time of that step
       }},
  };
  std::uint64_t step = 11;
  for (const auto& c : cases) {
    trustfly_VehicleState bad = f.state(step);
    c.spoil(bad);
    EXPECT_EQ(f.inputs.accept(bad), c.expected) << c.name;
    ASSERT_EQ(f.inputs.accept(f.state(step)), R::kNone) << "the genuine state after '" << c.name << "'";
    ++step;
  }
  // Replayed, duplicated and stale steps.
  EXPECT_EQ(f.inputs.accept(f.state(step - 1)), R::kOutOfOrder);
  EXPECT_EQ(f.inputs.accept(f.state(3)), R::kOutOfOrder);
  EXPECT_EQ(f.inputs.states().refused, std::size(cases) + 2);
  EXPECT_EQ(f.inputs.states().by_reason[static_cast<std::size_t>(R::kOutOfRange)], 9u);
  EXPECT_EQ(f.inputs.commands().refused, 0u);
}

TEST(ReceivedInputs, AForgedFutureStateDoesNotStallTheLearner) {
  Fixture f;  // real time
  const std::uint64_t jump = ReceivedInputLimits{}.max_step_jump_realtime;
  ASSERT_GT(f.spec.step_count(), 5 * jump) << "the scenario is long enough for the jump";
  ASSERT_EQ(f.inputs.accept(f.state(100)), R::kNone);
  // One forged state far ahead, repeated: refused every time, genuine ones go on.
  for (std::uint64_t k = 101; k < 110; ++k) {
    EXPECT_EQ(f.inputs.accept(f.state(k + 2 * jump)), R::kStepJump);
    ASSERT_EQ(f.inputs.accept(f.state(k)), R::kNone) << k;
  }
  // Exactly the jump bound is still accepted.
  EXPECT_EQ(f.inputs.accept(f.state(109 + jump)), R::kNone);
}

TEST(ReceivedInputs, InLockstepOnlyTheNextStepIsAccepted) {
  Fixture f(true);
  ASSERT_EQ(f.inputs.accept(f.state(100)), R::kNone);
  // A plausible state two steps ahead would make the learner wait for a command that
  // does not exist yet; refused, and the genuine stream goes on.
  EXPECT_EQ(f.inputs.accept(f.state(102)), R::kStepJump);
  EXPECT_EQ(f.inputs.accept(f.state(101)), R::kNone);
  EXPECT_EQ(f.inputs.accept(f.state(102)), R::kNone);
}

TEST(ReceivedInputs, ARealGapIsFollowedAfterResyncStatesInARow) {
  for (const bool lockstep : {true, false}) {
    Fixture f(lockstep);
    const ReceivedInputLimits limits;
    ASSERT_EQ(f.inputs.accept(f.state(63)), R::kNone);  // the late joiner's history ends...
    const std::uint64_t live = 63 + limits.max_step_jump_realtime + 500;  // ...and the live states are far ahead
    for (std::uint64_t i = 0; i + 1 < limits.resync_states; ++i)
      EXPECT_EQ(f.inputs.accept(f.state(live + i)), R::kStepJump) << i;
    EXPECT_EQ(f.inputs.accept(f.state(live + limits.resync_states - 1)), R::kNone);
    EXPECT_EQ(f.inputs.accept(f.state(live + limits.resync_states)), R::kNone);
    EXPECT_EQ(f.inputs.accept(f.state(70)), R::kOutOfOrder);
    // A genuine state between two forged ones ends their run: no resync.
    const std::uint64_t now = live + limits.resync_states;
    EXPECT_EQ(f.inputs.accept(f.state(now + 1000)), R::kStepJump);
    EXPECT_EQ(f.inputs.accept(f.state(now + 1)), R::kNone);
    EXPECT_EQ(f.inputs.accept(f.state(now + 1001)), R::kStepJump);
    EXPECT_EQ(f.inputs.accept(f.state(now + 2)), R::kNone);
    EXPECT_EQ(f.inputs.accept(f.state(now + 1002)), R::kStepJump);
  }
}

TEST(ReceivedInputs, EveryBadCommandIsRefusedWithItsReason) {
  Fixture f;
  // Before any state, only the command itself is checked.
  EXPECT_EQ(f.inputs.accept(f.command(400)), R::kNone);
  ASSERT_EQ(f.inputs.accept(f.state(2000)), R::kNone);
  const ReceivedInputLimits limits;
  struct Case {
    const char* name;
    R expected;
    void (*spoil)(trustfly_ActuatorCommand&);
  };
  const Case cases[] = {
      {"other vehicle", R::kWrongVehicle, [](auto& m) { m.vehicle_id = 0; }},
      {"NaN rotor", R::kNotFinite, [](auto& m) { m.rotor_speed_cmd_radps[0] = kNaN; }},
      {"NaN thrust", R::kNotFinite, [](auto& m) { m.thrust_N = kNaN; }},
      {"rotor beyond its limit", R::kOutOfRange, [](auto& m) { m.rotor_speed_cmd_radps[2] = 1e9; }},
      {"rotor backwards", R::kOutOfRange, [](auto& m) { m.rotor_speed_cmd_radps[2] = -1.0; }},
      {"time of another step", R::kStepTime, [](auto& m) { m.sim_time_s = 0.0; }},
  };
  for (const auto& c : cases) {
    trustfly_ActuatorCommand bad = f.command(2000);
    c.spoil(bad);
    EXPECT_EQ(f.inputs.accept(bad), c.expected) << c.name;
  }
  EXPECT_EQ(f.inputs.accept(f.command(2000 - limits.command_lag_max_steps)), R::kNone);
  EXPECT_EQ(f.inputs.accept(f.command(2000 - limits.command_lag_max_steps - 1)), R::kOutOfOrder);
  EXPECT_EQ(f.inputs.accept(f.command(2000 + limits.command_lead_max_steps)), R::kNone);
  EXPECT_EQ(f.inputs.accept(f.command(2000 + limits.command_lead_max_steps + 1)), R::kStepJump);
  EXPECT_EQ(f.inputs.commands().refused, std::size(cases) + 2);
  EXPECT_EQ(f.inputs.states().refused, 0u);

  char text[160];
  f.inputs.describe(text);
  EXPECT_STREQ(text,
               "refused commands 8 (wrong vehicle 1, not finite 2, out of range 2, step/time mismatch 1, out of order "
               "1, step jump 1)");
  ASSERT_EQ(f.inputs.accept(f.state(1)), R::kOutOfOrder);
  char small[24];
  f.inputs.describe(small);  // truncated, terminated
  EXPECT_EQ(std::string(small), "refused states 1 (out o");
}

TEST(ReceivedInputs, NeedsAPositivePeriod) {
  const ScenarioSpec spec = test::load_shipped_scenario("hover");
  EXPECT_THROW(ReceivedInputs(1, 0.0, 10, spec.vehicle.rotor, true), std::invalid_argument);
}

}  // namespace
}  // namespace tf::sim
