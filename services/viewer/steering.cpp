#include "steering.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace tf::viewer {
namespace {

using nlohmann::json;
constexpr std::string_view kSetpointTopic = "trustfly/reference/setpoint";
constexpr std::string_view kSelectionTopic = "trustfly/disturbance/ground_effect_selection";

[[noreturn]] void refuse(const std::string& what) { throw std::invalid_argument(what); }

double finite_number(const json& v, const std::string& where) {
  if (!v.is_number()) refuse(where + ": expected a number, got " + v.dump());
  const double x = v.get<double>();
  if (!std::isfinite(x)) refuse(where + ": expected a finite number");
  return x;
}

template <std::size_t N>
void finite_array(const json& object, const char* name, double (&out)[N]) {
  const auto it = object.find(name);
  if (it == object.end()) return;  // absent: zero
  if (!it->is_array() || it->size() != N)
    refuse(std::string(name) + ": expected an array of " + std::to_string(N) + " numbers, got " + it->dump());
  for (std::size_t i = 0; i < N; ++i) out[i] = finite_number((*it)[i], std::string(name) + "[" + std::to_string(i) + "]");
}

void finite_scalar(const json& object, const char* name, double& out) {
  if (const auto it = object.find(name); it != object.end()) out = finite_number(*it, name);
}

void check_known(const json& object, const std::set<std::string>& known, std::string_view type) {
  for (const auto& [key, value] : object.items()) {
    if (!known.count(key)) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      refuse("unknown field '" + key + "' for " + std::string(type) + " (known: " + list + ")");
    }
  }
}

std::uint32_t vehicle_id(const json& object, std::uint32_t fallback) {
  const auto it = object.find("vehicle_id");
  if (it == object.end()) return fallback;
  if (!it->is_number_unsigned() || it->get<std::uint64_t>() > 0xffffffffu)
    refuse("vehicle_id: expected an integer 0..4294967295, got " + it->dump());
  return it->get<std::uint32_t>();
}

/// An enum given by its number or its IDL name (Foxglove's Publish panel writes numbers).
int enum_value(const json& v, const std::string& where, std::initializer_list<std::pair<const char*, int>> names) {
  if (v.is_number_integer()) {
    const auto n = v.get<std::int64_t>();
    for (const auto& [name, value] : names)
      if (value == n) return value;
  } else if (v.is_string()) {
    for (const auto& [name, value] : names)
      if (v.get<std::string>() == name) return value;
  }
  std::string list;
  for (const auto& [name, value] : names) list += (list.empty() ? "" : ", ") + std::to_string(value) + " " + name;
  refuse(where + ": expected one of " + list + "; got " + v.dump());
}

trustfly_ReferenceSetpoint setpoint(const json& j, std::uint32_t default_vehicle) {
  check_known(j,
              {"vehicle_id", "step", "sim_time_s", "source_wall_time_ns", "mode", "position_ned_m", "velocity_ned_mps",
               "acceleration_ned_mps2", "jerk_ned_mps3", "snap_ned_mps4", "yaw_rad", "yaw_rate_radps",
               "yaw_accel_radps2", "q_ned_from_desired_wxyz", "angular_velocity_desired_radps",
               "angular_accel_desired_radps2", "thrust_N"},
              "trustfly::ReferenceSetpoint");
  trustfly_ReferenceSetpoint m{};
  m.vehicle_id = vehicle_id(j, default_vehicle);
  if (!j.contains("mode")) refuse("mode: required (0 CONTROL_MODE_POSITION or 1 CONTROL_MODE_ATTITUDE)");
  m.mode = static_cast<trustfly_ControlMode>(enum_value(
      j["mode"], "mode", {{"CONTROL_MODE_POSITION", trustfly_CONTROL_MODE_POSITION},
                          {"CONTROL_MODE_ATTITUDE", trustfly_CONTROL_MODE_ATTITUDE}}));
  if (m.mode == trustfly_CONTROL_MODE_POSITION && !j.contains("position_ned_m"))
    refuse("position_ned_m: required in position mode (NED, m; up is negative z)");
  finite_array(j, "position_ned_m", m.position_ned_m);
  finite_array(j, "velocity_ned_mps", m.velocity_ned_mps);
  finite_array(j, "acceleration_ned_mps2", m.acceleration_ned_mps2);
  finite_array(j, "jerk_ned_mps3", m.jerk_ned_mps3);
  finite_array(j, "snap_ned_mps4", m.snap_ned_mps4);
  finite_scalar(j, "yaw_rad", m.yaw_rad);
  finite_scalar(j, "yaw_rate_radps", m.yaw_rate_radps);
  finite_scalar(j, "yaw_accel_radps2", m.yaw_accel_radps2);
  m.q_ned_from_desired_wxyz[0] = 1.0;  // identity unless given
  finite_array(j, "q_ned_from_desired_wxyz", m.q_ned_from_desired_wxyz);
  const double qn = std::sqrt(m.q_ned_from_desired_wxyz[0] * m.q_ned_from_desired_wxyz[0] +
                              m.q_ned_from_desired_wxyz[1] * m.q_ned_from_desired_wxyz[1] +
                              m.q_ned_from_desired_wxyz[2] * m.q_ned_from_desired_wxyz[2] +
                              m.q_ned_from_desired_wxyz[3] * m.q_ned_from_desired_wxyz[3]);
  if (std::abs(qn - 1.0) > 1e-6) refuse("q_ned_from_desired_wxyz: expected a unit quaternion, norm " + std::to_string(qn));
  finite_array(j, "angular_velocity_desired_radps", m.angular_velocity_desired_radps);
  finite_array(j, "angular_accel_desired_radps2", m.angular_accel_desired_radps2);
  finite_scalar(j, "thrust_N", m.thrust_N);
  if (m.thrust_N < 0.0) refuse("thrust_N: expected >= 0 (0: hover thrust)");
  return m;
}

trustfly_GroundEffectSelection selection(const json& j, std::uint32_t default_vehicle) {
  check_known(j, {"vehicle_id", "step", "sim_time_s", "source_wall_time_ns", "model"},
              "trustfly::GroundEffectSelection");
  trustfly_GroundEffectSelection m{};
  m.vehicle_id = vehicle_id(j, default_vehicle);
  if (!j.contains("model")) refuse("model: required (0 none, 1 Cheeseman-Bennett, 2 Conyers)");
  m.model = static_cast<trustfly_GroundEffectModel>(
      enum_value(j["model"], "model", {{"GROUND_EFFECT_NONE", trustfly_GROUND_EFFECT_NONE},
                                       {"GROUND_EFFECT_CHEESEMAN_BENNETT", trustfly_GROUND_EFFECT_CHEESEMAN_BENNETT},
                                       {"GROUND_EFFECT_CONYERS", trustfly_GROUND_EFFECT_CONYERS}}));
  return m;
}

}  // namespace

bool is_steering_topic(std::string_view topic) { return topic == kSetpointTopic || topic == kSelectionTopic; }

SteeringMessage parse_steering_json(std::string_view topic, std::string_view text, std::uint32_t default_vehicle_id) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e999
    refuse(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) refuse("expected a JSON object of the topic's fields");
  // The stamp is the viewer's: step, sim_time_s and source_wall_time_ns are accepted (the
  // Publish panel's template has them) but checked and then overwritten.
  for (const char* stamp : {"step", "sim_time_s", "source_wall_time_ns"}) {
    if (const auto it = j.find(stamp); it != j.end()) finite_number(*it, stamp);
  }
  if (topic == kSetpointTopic) return setpoint(j, default_vehicle_id);
  if (topic == kSelectionTopic) return selection(j, default_vehicle_id);
  refuse("topic '" + std::string(topic) + "' cannot be published from the viewer (only " + std::string(kSetpointTopic) +
         " and " + std::string(kSelectionTopic) + ")");
}

}  // namespace tf::viewer
