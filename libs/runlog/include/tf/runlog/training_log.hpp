#pragma once
// A run log as per-step samples for offline model training (`trustfly model train
// --kind`): the measured state of each step and the actuator command computed from it,
// read by read_run_log.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tf/dynamics/types.hpp"
#include "tf/esn/quadrotor_io.hpp"
#include "tf/runlog/reader.hpp"

namespace tf::runlog {

struct TrainingSample {
  std::uint64_t step = 0;
  double time_s = 0.0;
  esn::StateSample state;  ///< the measured state
  bool has_command = false;
  /// The rotor speeds the controller commanded at this step (what the plant applied
  /// over [t_k, t_k + T_s]), and the law's own thrust/torque before allocation.
  dynamics::RotorSpeeds rotor_speed_cmd_radps{};
  double commanded_thrust_N = 0.0;
  Eigen::Vector3d commanded_torque_body_Nm = Eigen::Vector3d::Zero();
};

struct TrainingLog {
  std::string path;
  std::uint32_t vehicle_id = 0;
  std::vector<TrainingSample> samples;  ///< by step, every step with a logged measured state
  std::size_t command_count = 0;        ///< samples with a command
};

/// The samples of a decoded run. Throws std::runtime_error naming the file and the
/// topic when it has no measured state or no command, and the topics it has.
TrainingLog training_log(const LoggedRun& run);

/// read_run_log, then training_log.
TrainingLog read_training_log(const std::filesystem::path& path, std::optional<std::uint32_t> vehicle_id = std::nullopt);

}  // namespace tf::runlog
