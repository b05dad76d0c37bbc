#pragma once
// One process, no DDS: the batch runner behind `trustfly sim`.
#include <cstdint>
#include <string>
#include <vector>

#include "tf/sim/run_record.hpp"
#include "tf/sim/scenario.hpp"
#include "tf/sim/step_observer.hpp"

namespace tf::sim {

struct RunResult {
  std::string controller;
  std::uint64_t seed = 0;
  std::vector<StepRecord> rows;  ///< steps 0..N (the last row has no command)
  TrackingMetrics metrics;
  double wall_time_s = 0.0;
};

/// Whether run_embedded keeps every step's row in RunResult::rows. A row is ~700 bytes:
/// building and keeping them costs about as much as flying the step (compare `trustfly
/// sim` with and without `--out`), so callers that need only the metrics say kNone.
enum class KeepRows { kAll, kNone };

/// Flies the scenario once with the named controller and run seed. `observer`, when
/// given, sees every step (see step_observer.hpp); it does not change the run. The
/// metrics are accumulated step by step either way (exact sums: the same bits as
/// tracking_metrics over the rows).
RunResult run_embedded(const ScenarioSpec& spec, const std::string& controller, std::uint64_t run_seed,
                       StepObserver* observer = nullptr, KeepRows keep_rows = KeepRows::kAll);

/// Fills the per-step observables shared by the embedded runner and the services.
StepRecord make_step_record(std::uint64_t step, double time_s, const dynamics::RigidBodyState& truth,
                            const dynamics::RigidBodyState& measured, const trajectory::ReferencePoint& reference);

}  // namespace tf::sim
