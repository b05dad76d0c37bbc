#include "flight_log.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "tf/bridge/messages.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/mcap/reader.hpp"

namespace tf::cli {

FlightLog read_flight_log(const std::filesystem::path& path, std::int64_t vehicle_id) {
  FlightLog log;
  log.path = path.string();
  std::map<std::uint64_t, FlightSample> by_step;
  std::set<std::string> topics;
  bool vehicle_known = vehicle_id >= 0;
  if (vehicle_known) log.vehicle_id = static_cast<std::uint32_t>(vehicle_id);
  try {
    const mcap::Reader reader(path);
    reader.for_each_message([&](const mcap::Channel& channel, const mcap::MessageView& message) {
      topics.insert(channel.topic);
      const bool is_state = channel.topic == kMeasuredStateTopic;
      const bool is_command = channel.topic == kActuatorCommandTopic;
      if (!is_state && !is_command) return;
      const auto where = [&] {
        return channel.topic + " message " + std::to_string(message.sequence) + " (log time " +
               std::to_string(message.log_time_ns) + " ns)";
      };
      try {
        if (is_state) {
          const auto m = dds::decode<trustfly_VehicleState>(message.data);
          if (!vehicle_known) {
            log.vehicle_id = m->vehicle_id;
            vehicle_known = true;
          }
          if (m->vehicle_id != log.vehicle_id) return;
          ++log.state_messages;
          const dynamics::RigidBodyState s = bridge::rigid_body_state(m.get());
          FlightSample& sample = by_step[m->step];
          sample.step = m->step;
          esn::StateSample x;
          x.step = m->step;
          x.position_ned_m = s.position_ned_m;
          x.velocity_ned_mps = s.velocity_ned_mps;
          x.R_ned_from_body = s.R_ned_from_body;
          x.angular_velocity_body_radps = s.angular_velocity_body_radps;
          if (sample.has_state &&
              (sample.state.position_ned_m != x.position_ned_m || sample.time_s != m->sim_time_s)) {
            throw std::runtime_error("step " + std::to_string(m->step) + " logged twice with different states");
          }
          sample.has_state = true;
          sample.time_s = m->sim_time_s;
          sample.state = x;
        } else {
          const auto m = dds::decode<trustfly_ActuatorCommand>(message.data);
          if (vehicle_known && m->vehicle_id != log.vehicle_id) return;
          ++log.command_messages;
          FlightSample& sample = by_step[m->step];
          sample.step = m->step;
          const bridge::ActuatorCommand c = bridge::actuator_command(m.get());
          if (sample.has_command && sample.rotor_speed_cmd_radps != c.rotor_speed_cmd_radps) {
            throw std::runtime_error("step " + std::to_string(m->step) + " has two different commands");
          }
          sample.has_command = true;
          sample.rotor_speed_cmd_radps = c.rotor_speed_cmd_radps;
          sample.commanded_thrust_N = c.thrust_torque.thrust_N;
          sample.commanded_torque_body_Nm = c.thrust_torque.torque_body_Nm;
        }
      } catch (const dds::CdrError& e) {
        throw std::runtime_error(where() + ": " + e.what());
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(where() + ": " + e.what());
      }
    });
  } catch (const std::exception& e) {
    throw std::runtime_error(log.path + ": " + e.what());
  }
  const auto missing = [&](const char* topic) {
    std::string listed;
    for (const auto& t : topics) listed += (listed.empty() ? "" : ", ") + t;
    return std::runtime_error(log.path + ": no messages on topic '" + topic + "' (topics in the file: " +
                              (listed.empty() ? "none" : listed) + ")");
  };
  if (log.state_messages == 0) throw missing(kMeasuredStateTopic);
  if (log.command_messages == 0) throw missing(kActuatorCommandTopic);
  log.samples.reserve(by_step.size());
  for (auto& [step, sample] : by_step) {
    // A command without its state (e.g. the logger started late) carries nothing usable.
    if (sample.has_state) log.samples.push_back(sample);
  }
  return log;
}

}  // namespace tf::cli
