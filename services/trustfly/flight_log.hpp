#pragma once
// A recorded flight (MCAP from trustfly-logger or `trustfly sim --out`) as per-step
// samples for offline model training: the measured state of each step and the
// actuator command computed from it. Shared by every `trustfly model train --kind`.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tf/dynamics/types.hpp"
#include "tf/esn/quadrotor_io.hpp"

namespace tf::cli {

inline constexpr const char* kMeasuredStateTopic = "trustfly/state/measured";
inline constexpr const char* kActuatorCommandTopic = "trustfly/actuator/command";

struct FlightSample {
  std::uint64_t step = 0;
  double time_s = 0.0;
  bool has_state = false;
  esn::StateSample state;
  bool has_command = false;
  /// The rotor speeds the controller commanded at this step (what the plant applied
  /// over [t_k, t_k + T_s]), and the law's own thrust/torque before allocation.
  dynamics::RotorSpeeds rotor_speed_cmd_radps{};
  double commanded_thrust_N = 0.0;
  Eigen::Vector3d commanded_torque_body_Nm = Eigen::Vector3d::Zero();
};

struct FlightLog {
  std::string path;
  std::uint32_t vehicle_id = 0;
  std::vector<FlightSample> samples;  ///< by step, every step with a logged state
  std::size_t state_messages = 0, command_messages = 0;
};

/// Reads the measured states and commands of one vehicle (the first one seen if
/// `vehicle_id` < 0). Throws std::runtime_error naming the file and what is wrong
/// (unreadable or damaged MCAP, a topic missing, a sample that does not decode, a step
/// logged twice with different contents).
FlightLog read_flight_log(const std::filesystem::path& path, std::int64_t vehicle_id = -1);

}  // namespace tf::cli
