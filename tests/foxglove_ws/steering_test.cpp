// What a viewer client may publish: JSON from Foxglove's Publish panel becomes our IDL
// types only when every field is known, finite, of the right length and in range; the
// error names the field and what was expected.
#include <gtest/gtest.h>

#include "steering.hpp"

using tf::viewer::parse_steering_json;

namespace {

constexpr const char* kSetpoint = "trustfly/reference/setpoint";
constexpr const char* kSelection = "trustfly/disturbance/ground_effect_selection";

void expect_refused(const char* topic, const std::string& json, const std::string& names) {
  try {
    parse_steering_json(topic, json, 1);
    ADD_FAILURE() << "accepted " << json;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << json << " -> " << e.what();
  }
}

}  // namespace

TEST(ViewerSteering, AcceptsAPositionSetpoint) {
  const auto m = std::get<trustfly_ReferenceSetpoint>(parse_steering_json(
      kSetpoint, R"({"vehicle_id":3,"mode":0,"position_ned_m":[1,-2,-1.5],"yaw_rad":0.25,"step":7})", 1));
  EXPECT_EQ(m.vehicle_id, 3u);
  EXPECT_EQ(m.mode, trustfly_CONTROL_MODE_POSITION);
  EXPECT_EQ(m.position_ned_m[0], 1.0);
  EXPECT_EQ(m.position_ned_m[1], -2.0);
  EXPECT_EQ(m.position_ned_m[2], -1.5);
  EXPECT_EQ(m.yaw_rad, 0.25);
  EXPECT_EQ(m.velocity_ned_mps[0], 0.0);         // absent: zero
  EXPECT_EQ(m.q_ned_from_desired_wxyz[0], 1.0);  // absent: identity
  EXPECT_EQ(m.step, 0u);                         // the stamp is the viewer's to write
}

TEST(ViewerSteering, AcceptsEnumsByNameAndTheDefaultVehicle) {
  const auto m = std::get<trustfly_ReferenceSetpoint>(parse_steering_json(
      kSetpoint, R"({"mode":"CONTROL_MODE_ATTITUDE","q_ned_from_desired_wxyz":[0,1,0,0],"thrust_N":9.5})", 5));
  EXPECT_EQ(m.vehicle_id, 5u);
  EXPECT_EQ(m.mode, trustfly_CONTROL_MODE_ATTITUDE);
  EXPECT_EQ(m.thrust_N, 9.5);
  const auto g = std::get<trustfly_GroundEffectSelection>(parse_steering_json(kSelection, R"({"model":2})", 1));
  EXPECT_EQ(g.model, trustfly_GROUND_EFFECT_CONYERS);
  const auto n = std::get<trustfly_GroundEffectSelection>(
      parse_steering_json(kSelection, R"({"model":"GROUND_EFFECT_NONE","vehicle_id":2})", 1));
  EXPECT_EQ(n.model, trustfly_GROUND_EFFECT_NONE);
  EXPECT_EQ(n.vehicle_id, 2u);
}

TEST(ViewerSteering, RefusesWhatIsNotASafeSetpoint) {
  expect_refused(kSetpoint, "{", "not JSON");
  expect_refused(kSetpoint, "[1,2]", "expected a JSON object");
  expect_refused(kSetpoint, R"({"position_ned_m":[0,0,-1]})", "mode: required");
  expect_refused(kSetpoint, R"({"mode":4,"position_ned_m":[0,0,-1]})", "mode: expected one of 0 CONTROL_MODE_POSITION");
  expect_refused(kSetpoint, R"({"mode":"CONTROL_MODE_FAILSAFE_LEVEL"})", "mode: expected one of");
  expect_refused(kSetpoint, R"({"mode":0})", "position_ned_m: required in position mode");
  expect_refused(kSetpoint, R"({"mode":0,"position_ned_m":[0,0]})", "position_ned_m: expected an array of 3 numbers");
  expect_refused(kSetpoint, R"({"mode":0,"position_ned_m":[0,0,"-1"]})", "position_ned_m[2]: expected a number");
  // Infinities cannot be written in JSON; a number beyond a double is refused as it is read.
  expect_refused(kSetpoint, R"({"mode":0,"position_ned_m":[0,0,1e999]})", "number overflow parsing '1e999'");
  expect_refused(kSetpoint, R"({"mode":0,"position_ned_m":[0,0,-1],"yaw_rad":-1e400})", "number overflow");
  expect_refused(kSetpoint, R"({"mode":0,"position_ned_m":[0,0,-1],"yaw_rad":NaN})", "not JSON");
  expect_refused(kSetpoint, R"({"mode":0,"position_ned_m":[0,0,-1],"positon_ned_m":[0,0,0]})",
                 "unknown field 'positon_ned_m'");
  expect_refused(kSetpoint, R"({"mode":1,"q_ned_from_desired_wxyz":[1,1,0,0]})", "expected a unit quaternion");
  expect_refused(kSetpoint, R"({"mode":1,"thrust_N":-1})", "thrust_N: expected >= 0");
  expect_refused(kSetpoint, R"({"mode":0,"position_ned_m":[0,0,-1],"vehicle_id":-1})", "vehicle_id: expected an integer");
  expect_refused(kSetpoint, R"({"mode":0,"position_ned_m":[0,0,-1],"step":"x"})", "step: expected a number");
  expect_refused(kSelection, R"({"model":3})", "model: expected one of 0 GROUND_EFFECT_NONE");
  expect_refused(kSelection, R"({"model":1.5})", "model: expected one of");
  expect_refused(kSelection, R"({})", "model: required");
  expect_refused(kSelection, R"({"model":1,"extra":true})", "unknown field 'extra'");
  expect_refused("trustfly/actuator/command", R"({"thrust_N":1})", "cannot be published from the viewer");
}
