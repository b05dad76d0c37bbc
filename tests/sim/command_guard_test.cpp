// The last line of defence: whatever the law computes, ControllerRole sends only finite
// commands within the rotor limits (the last valid one, hover before the first,
// otherwise), counted; and the plant refuses commands and disturbances it cannot use.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <memory>

#include "sim_test_support.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/dynamics/motor_lag.hpp"
#include "tf/bridge/plant_inputs.hpp"
#include "tf/sim/roles.hpp"
#include "tf/sim/summary.hpp"

namespace tf::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A broken law: hover thrust, except on the steps listed, where it returns `bad`.
class BrokenLaw : public control::Controller {
 public:
  BrokenLaw(double hover_thrust_N, dynamics::ThrustTorque bad) : hover_N_(hover_thrust_N), bad_(bad) {}
  dynamics::ThrustTorque update(const dynamics::RigidBodyState&, const control::ReferencePoint&, double) override {
    ++calls_;
    if (calls_ == 3 || calls_ == 4 || calls_ == 1) return bad_;
    return {hover_N_ * (1.0 + 0.01 * calls_), Eigen::Vector3d::Zero()};
  }
  const control::ControllerStatus& status() const override { return status_; }
  void set_compensation(const control::DisturbanceCompensation&) override {}
  void reset() override { calls_ = 0; }

 private:
  double hover_N_;
  dynamics::ThrustTorque bad_;
  int calls_ = 0;
  control::ControllerStatus status_;
};

ScenarioSpec with_broken_law(dynamics::ThrustTorque bad) {
  ScenarioSpec spec = test::load_shipped_scenario("hover");
  const double hover_N = spec.vehicle.mass_kg * spec.vehicle.gravity_mps2;
  spec.controllers.make = [=](const std::string&) { return std::make_unique<BrokenLaw>(hover_N, bad); };
  spec.controllers.make_for_run = nullptr;
  return spec;
}

TEST(CommandGuard, ANonFiniteLawOutputIsNeverSent) {
  for (const auto& bad : {dynamics::ThrustTorque{kNaN, Eigen::Vector3d::Zero()},
                          dynamics::ThrustTorque{1.0, Eigen::Vector3d(0.0, kNaN, 0.0)},
                          dynamics::ThrustTorque{std::numeric_limits<double>::infinity(), Eigen::Vector3d::Zero()}}) {
    const ScenarioSpec spec = with_broken_law(bad);
    ControllerRole role(spec, "broken");
    const dynamics::RigidBodyState at_rest;
    // Call 1 is bad: hover speeds go out (no valid command yet).
    const auto first = role.compute(0.0, at_rest);
    EXPECT_EQ(first.rotor_speed_cmd_radps, dynamics::hover_rotor_speeds(spec.vehicle, spec.vehicle.mass_kg));
    EXPECT_EQ(role.commands_replaced(), 1u);
    const auto second = role.compute(0.002, at_rest);  // valid
    ASSERT_TRUE(dynamics::rotor_command_in_range(spec.vehicle.rotor, second.rotor_speed_cmd_radps));
    const dynamics::RotorSpeeds valid = second.rotor_speed_cmd_radps;
    for (int k = 3; k <= 4; ++k) {  // bad: the last valid command again
      const auto c = role.compute(0.002 * k, at_rest);
      EXPECT_EQ(c.rotor_speed_cmd_radps, valid) << "call " << k;
      EXPECT_TRUE(std::isfinite(c.thrust_torque.thrust_N));
      EXPECT_TRUE(c.thrust_torque.torque_body_Nm.allFinite());
    }
    EXPECT_EQ(role.commands_replaced(), 3u);
    EXPECT_NE(role.compute(0.01, at_rest).rotor_speed_cmd_radps, valid) << "a valid output goes out again";
    EXPECT_EQ(role.commands_replaced(), 3u);
  }
}

TEST(PlantInputs, RefusesCommandsAndDisturbancesItCannotUse) {
  const ScenarioSpec spec = test::load_shipped_scenario("hover");
  bridge::PlantInputs inputs(spec.vehicle.rotor);
  trustfly_ActuatorCommand c{};
  for (double& w : c.rotor_speed_cmd_radps) w = 500.0;
  EXPECT_TRUE(inputs.accept(c));
  c.rotor_speed_cmd_radps[2] = kNaN;
  EXPECT_FALSE(inputs.accept(c));
  c.rotor_speed_cmd_radps[2] = -1.0;
  EXPECT_FALSE(inputs.accept(c));
  c.rotor_speed_cmd_radps[2] = 1e9;
  EXPECT_FALSE(inputs.accept(c));
  c.rotor_speed_cmd_radps[2] = spec.vehicle.rotor.max_speed_radps;
  EXPECT_TRUE(inputs.accept(c)) << "the limit itself is in range";
  EXPECT_EQ(inputs.commands_refused(), 3u);

  trustfly_DisturbanceWrench w{};
  w.thrust_ratio = 1.0;
  EXPECT_TRUE(inputs.accept(w));
  w.force_ned_N[1] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(inputs.accept(w));
  w.force_ned_N[1] = 0.0;
  w.thrust_ratio = -3.0;
  EXPECT_FALSE(inputs.accept(w));
  w.thrust_ratio = 1.0;
  w.wind_velocity_ned_mps[0] = kNaN;
  EXPECT_FALSE(inputs.accept(w));
  EXPECT_EQ(inputs.wrenches_refused(), 3u);
}

TEST(Crash, ADroppedVehicleIsReportedByTheRunAndTheSummary) {
  ScenarioSpec spec = test::load_shipped_scenario("hover");
  spec.duration_s = 2.0;
  spec.initial_state.position_ned_m = Eigen::Vector3d(0, 0, -3);
  spec.plant.initial_rotor_speed_radps = dynamics::RotorSpeeds{0, 0, 0, 0};
  spec.controllers.open_loop_rotor_speed_radps = dynamics::RotorSpeeds{0, 0, 0, 0};
  const RunResult run = run_embedded(spec, "none", spec.seed, nullptr, KeepRows::kNone);
  ASSERT_TRUE(run.crash);
  EXPECT_NEAR(run.crash->time_s, std::sqrt(2 * 3 / spec.vehicle.gravity_mps2), 0.05);  // drag slows it a little
  EXPECT_GT(run.crash->impact_speed_mps, 7.0);
  const ControllerSummary summary = summarize(spec, "none", {run});
  EXPECT_EQ(summary.crashes, 1u);
  const std::string table = format_table(spec, {summary});
  EXPECT_NE(table.find("none: crashed at t = "), std::string::npos) << table;
  EXPECT_NE(table.find(" s, impact "), std::string::npos) << table;
  const auto json = summary_json(spec, {summary});
  EXPECT_EQ(json[0]["crashes"], 1) << json;
  EXPECT_NEAR(json[0]["crash"]["time_s"].get<double>(), run.crash->time_s, 1e-12) << json;
  EXPECT_GT(json[0]["crash"]["impact_speed_mps"].get<double>(), 7.0) << json;

  spec.initial_state.position_ned_m = Eigen::Vector3d(0, 0, 0);  // resting, rotors off: no crash
  const RunResult resting = run_embedded(spec, "none", spec.seed, nullptr, KeepRows::kNone);
  EXPECT_FALSE(resting.crash);
  const auto resting_json = summary_json(spec, {summarize(spec, "none", {resting})});
  EXPECT_EQ(resting_json[0]["crashes"], 0) << resting_json;
  EXPECT_TRUE(resting_json[0]["crash"].is_null()) << resting_json;
}

}  // namespace
}  // namespace tf::sim
