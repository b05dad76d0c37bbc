#include "tf/report/esp.hpp"

#include "tf/esn/quadrotor_io.hpp"
#include "tf/sim/learning_controller.hpp"
#include "tf/sim/roles.hpp"

namespace tf::report {

std::optional<esn::EspReport> esp_index_of_run(const sim::ScenarioSpec& spec, const runlog::LoggedRun& run,
                                               std::string& why_not) {
  if (!run.run) {
    why_not = "the log has no trustfly_run metadata (scenario and seed), so the reservoir cannot be rebuilt";
    return std::nullopt;
  }
  const sim::ControllerRole role(spec, run.run->controller, run.run->seed);
  const sim::LearningController* learning = role.learning();
  if (learning == nullptr) {
    why_not = "controller '" + run.run->controller + "' has no ESN";
    return std::nullopt;
  }
  const esn::DeepReservoir& reservoir = learning->learner().reservoir();
  const int washout = reservoir.config().washout_steps;
  if (run.rows.size() <= static_cast<std::size_t>(washout) + 1) {
    why_not = "the run has " + std::to_string(run.rows.size()) + " steps, not more than the washout of " +
              std::to_string(washout);
    return std::nullopt;
  }
  // The learner sees the measured state (what the controller gets); truth if not logged.
  Eigen::MatrixXd inputs(reservoir.input_count(), static_cast<Eigen::Index>(run.rows.size()));
  for (std::size_t k = 0; k < run.rows.size(); ++k) {
    const auto& row = run.rows[k];
    const dynamics::RigidBodyState& x = run.has_measured ? row.measured : row.truth;
    esn::encode_input(sim::esn_state_sample(row.step, x), inputs.col(static_cast<Eigen::Index>(k)));
  }
  return esn::esp_index(reservoir, inputs, esn::EspOptions{});
}

}  // namespace tf::report
