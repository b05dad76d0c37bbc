#include "tf/sim/scenario.hpp"

#include <cmath>

namespace tf::sim {

std::uint64_t ScenarioSpec::step_count() const {
  return static_cast<std::uint64_t>(std::llround(duration_s / control_period_s));
}

void ScenarioSpec::validate() const {
  params::check_fields<ScenarioSpec>(*this, kScenarioFields);
  params::check_fields<ScenarioSpec>(*this, kLockstepFields, "lockstep.");
}

// Distinct odd constants mixed through SplitMix64: independent streams per purpose.
std::uint64_t sensor_seed(std::uint64_t run_seed) { return disturbance::splitmix64(run_seed ^ 0x5e5e5e5e0001ULL); }
std::uint64_t disturbance_seed(std::uint64_t run_seed) { return disturbance::splitmix64(run_seed ^ 0xd15707b0002ULL); }
std::uint64_t learner_seed(std::uint64_t run_seed) { return disturbance::splitmix64(run_seed ^ 0x1ea43e40003ULL); }
std::uint64_t sensor_suite_seed(std::uint64_t run_seed) { return disturbance::splitmix64(run_seed ^ 0x5e5e5a17e0004ULL); }
std::uint64_t estimator_seed(std::uint64_t run_seed) { return disturbance::splitmix64(run_seed ^ 0xe57e57e0005ULL); }

LearningControllerParams learning_params_for_run(const ControllerSettings& settings, const ControllerContext& context) {
  LearningControllerParams p = settings.learning;
  p.reservoir.seed = learner_seed(context.run_seed);
  p.model.sample_time_s = context.control_period_s;
  p.external_learner = context.external_learner;
  return p;
}

}  // namespace tf::sim
