#include "tf/dds/topic_table.hpp"

#include <array>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tf::dds {
namespace {

using std::chrono::milliseconds;
using std::chrono::nanoseconds;
using std::chrono::seconds;
constexpr nanoseconds kNone{0};

// Deadlines are the 500 Hz real-time defaults (period 2 ms): a state or command that
// has not arrived in 5 periods is a missed deadline. Services running at other rates
// scale them from their config (QosOverrides).
constexpr std::array kTopics{
    TopicSpec{"state_true", "trustfly/state/true", "trustfly::VehicleState", Reliability::kReliable,
              Durability::kVolatile, 16, kNone, seconds(1), "plant", "every plant step",
              "true vehicle state (ground truth, for metrics and logging)",
              DestinationOrder::kBySourceTimestamp,
              "plant replay",
              "disturbance logger launcher viewer operator tools replay"},
    TopicSpec{"state_measured", "trustfly/state/measured", "trustfly::VehicleState",
              Reliability::kReliable, Durability::kVolatile, 16, milliseconds(10), seconds(1),
              "plant", "every plant step",
              "measured vehicle state (truth + sensor bias and noise); drives controller and learner",
              DestinationOrder::kBySourceTimestamp,
              "plant replay",
              "controller learner logger viewer operator tools replay"},
    TopicSpec{"sensor_samples", "trustfly/sensors/samples", "trustfly::SensorSamples", Reliability::kReliable,
              Durability::kVolatile, 16, milliseconds(10), seconds(1), "plant",
              "every plant step (state_source: estimated)",
              "IMU samples and aiding fixes of the control period, rotor speeds, ground contact",
              DestinationOrder::kBySourceTimestamp,
              "plant replay",
              "estimator logger tools replay"},
    TopicSpec{"state_estimated", "trustfly/state/estimated", "trustfly::VehicleState",
              Reliability::kReliable, Durability::kVolatile, 16, milliseconds(10), seconds(1),
              "estimator", "once per sensor batch (same step)",
              "the error-state Kalman filter's estimate; drives controller and learner (state_source: estimated)",
              DestinationOrder::kBySourceTimestamp,
              "estimator replay",
              "controller learner logger viewer operator tools replay"},
    TopicSpec{"actuator_command", "trustfly/actuator/command", "trustfly::ActuatorCommand",
              Reliability::kReliable, Durability::kVolatile, 16, milliseconds(10), seconds(1),
              "controller", "once per measured state (same step)",
              "thrust, body torques and rotor speed commands",
              DestinationOrder::kBySourceTimestamp,
              "controller replay",
              "plant learner logger viewer tools replay"},
    TopicSpec{"disturbance_wrench", "trustfly/disturbance/wrench", "trustfly::DisturbanceWrench",
              Reliability::kReliable, Durability::kVolatile, 16, kNone, seconds(1), "disturbance",
              "once per true state (same step)",
              "external force/torque, ground-effect thrust ratio, wind velocity, per-source components",
              DestinationOrder::kBySourceTimestamp,
              "disturbance replay",
              "plant logger viewer tools replay"},
    TopicSpec{"reference_setpoint", "trustfly/reference/setpoint", "trustfly::ReferenceSetpoint",
              Reliability::kReliable, Durability::kVolatile, 4, kNone, kNone,
              "external program (offboard); optional",
              "any rate; the newest sample takes over from the scenario trajectory",
              "position/velocity/acceleration/jerk/snap/yaw reference or attitude reference",
              DestinationOrder::kByReceptionTimestamp,
              "operator replay",
              "controller logger viewer tools replay"},
    TopicSpec{"esn_weights", "trustfly/learner/esn_weights", "trustfly::EsnWeightSnapshot",
              Reliability::kReliable, Durability::kTransientLocal, 1, seconds(1), seconds(2),
              "learner", "after each retraining",
              "ESN readout weights with version, reservoir fingerprint and training statistics",
              DestinationOrder::kBySourceTimestamp,
              "learner replay",
              "controller logger viewer tools replay"},
    TopicSpec{"residual_estimate", "trustfly/learner/residual", "trustfly::ResidualEstimate",
              Reliability::kReliable, Durability::kVolatile, 16, kNone, kNone, "learner",
              "every step", "learner's residual force/torque estimate and its label",
              DestinationOrder::kBySourceTimestamp,
              "learner replay",
              "controller logger viewer tools replay"},
    TopicSpec{"controller_status", "trustfly/controller/status", "trustfly::ControllerStatus",
              Reliability::kReliable, Durability::kVolatile, 16, kNone, seconds(1), "controller",
              "every control step",
              "tracking errors, mass/inertia estimates, mode, snapshot use, loop latency",
              DestinationOrder::kBySourceTimestamp,
              "controller replay",
              "logger launcher viewer operator tools replay"},
    TopicSpec{"heartbeat", "trustfly/service/heartbeat", "trustfly::ServiceHeartbeat",
              Reliability::kReliable, Durability::kTransientLocal, 1, seconds(2), seconds(2),
              "every service", "2 Hz and on each state change", "service liveness and state",
              DestinationOrder::kBySourceTimestamp,
              "plant disturbance controller learner logger replay",
              "plant controller learner logger launcher replay viewer operator tools"},
    TopicSpec{"ground_effect_selection", "trustfly/disturbance/ground_effect_selection",
              "trustfly::GroundEffectSelection", Reliability::kReliable,
              Durability::kTransientLocal, 1, kNone, kNone, "any program (operator)",
              "on change", "run-time choice of ground-effect model (0 none, 1 CB, 2 Conyers)",
              DestinationOrder::kByReceptionTimestamp,
              "operator replay",
              "disturbance logger viewer tools replay"},
};

std::string format_duration(nanoseconds d) {
  if (d == kNone) return "-";
  const auto ms = std::chrono::duration_cast<milliseconds>(d).count();
  if (ms % 1000 == 0) return std::to_string(ms / 1000) + " s";
  return std::to_string(ms) + " ms";
}

}  // namespace

std::span<const TopicSpec> topic_table() { return kTopics; }

std::span<const std::string_view> security_roles() {
  static constexpr std::array<std::string_view, 11> kRoles{"plant",  "disturbance", "controller", "learner",
                                                           "logger", "launcher",    "replay",     "viewer",
                                                           "operator", "tools",     "estimator"};
  return kRoles;
}

const TopicSpec& topic_spec(std::string_view id) {
  for (const auto& spec : kTopics) {
    if (spec.id == id) return spec;
  }
  std::string known;
  for (const auto& spec : kTopics) known += (known.empty() ? "" : ", ") + std::string(spec.id);
  throw std::out_of_range("unknown topic id '" + std::string(id) + "'; known: " + known);
}

const TopicSpec* find_topic_by_name(std::string_view name) {
  for (const auto& spec : kTopics) {
    if (spec.name == name) return &spec;
  }
  return nullptr;
}

std::string format_topic_table() {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line, "%-46s %-32s %-11s %-15s %-9s %-9s %-9s %s\n", "TOPIC", "TYPE",
                "RELIABILITY", "DURABILITY", "HISTORY", "DEADLINE", "LIVELINESS", "PUBLISHER");
  out << line;
  for (const auto& s : kTopics) {
    const std::string history =
        s.history_depth == 0 ? "all" : "last " + std::to_string(s.history_depth);
    std::snprintf(line, sizeof line, "%-46.*s %-32.*s %-11s %-15s %-9s %-9s %-9s %.*s\n",
                  static_cast<int>(s.name.size()), s.name.data(), static_cast<int>(s.type_name.size()),
                  s.type_name.data(),
                  s.reliability == Reliability::kReliable ? "reliable" : "best-effort",
                  s.durability == Durability::kTransientLocal ? "transient-local" : "volatile",
                  history.c_str(), format_duration(s.deadline).c_str(),
                  format_duration(s.liveliness_lease).c_str(), static_cast<int>(s.publisher.size()),
                  s.publisher.data());
    out << line;
  }
  return out.str();
}

}  // namespace tf::dds
