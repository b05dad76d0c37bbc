#pragma once
// Helpers of the sim integration tests: shipped scenarios by name, error norms per row.
#include <string>
#include <vector>

#include "tf/sim/embedded_run.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::sim::test {

/// configs/scenarios/<name>.yaml of the source tree (TRUSTFLY_SOURCE_DIR); fails the
/// test (throws) if the variable is unset.
ScenarioSpec load_shipped_scenario(const std::string& name);

/// |p - p_ref| of one row, m.
double position_error_m(const StepRecord& row);

/// Largest position error / attitude error angle over rows with t in [t0_s, t1_s).
double max_position_error_m(const std::vector<StepRecord>& rows, double t0_s, double t1_s);
double max_attitude_error_rad(const std::vector<StepRecord>& rows, double t0_s, double t1_s);

}  // namespace tf::sim::test
