#include "tf/runlog/training_log.hpp"

#include <stdexcept>

#include "tf/sim/learning_controller.hpp"

namespace tf::runlog {

TrainingLog training_log(const LoggedRun& run) {
  TrainingLog log;
  log.path = run.file;
  log.vehicle_id = run.vehicle_id;
  for (std::size_t i = 0; i < run.rows.size(); ++i) {
    const sim::StepRecord& row = run.rows[i];
    const LoggedStep& logged = run.logged[i];
    if (!logged.measured) continue;
    TrainingSample sample;
    sample.step = row.step;
    sample.time_s = row.time_s;
    sample.state = sim::esn_state_sample(row.step, row.measured);
    if (logged.command) {
      sample.has_command = true;
      sample.rotor_speed_cmd_radps = logged.command->rotor_speed_cmd_radps;
      sample.commanded_thrust_N = logged.command->thrust_torque.thrust_N;
      sample.commanded_torque_body_Nm = logged.command->thrust_torque.torque_body_Nm;
      ++log.command_count;
    }
    log.samples.push_back(sample);
  }
  const auto missing = [&](const char* topic) {
    return std::runtime_error(run.file + ": no messages on topic '" + topic + "' of vehicle " +
                              std::to_string(run.vehicle_id) + " (topics in the file: " + run.topics_in_file() + ")");
  };
  if (log.samples.empty()) throw missing("trustfly/state/measured");
  if (log.command_count == 0) throw missing("trustfly/actuator/command");
  return log;
}

TrainingLog read_training_log(const std::filesystem::path& path, std::optional<std::uint32_t> vehicle_id) {
  return training_log(read_run_log(path.string(), vehicle_id));
}

}  // namespace tf::runlog
