#include "sim_test_support.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "tf/scenario/scenario_loader.hpp"

namespace tf::sim::test {

ScenarioSpec load_shipped_scenario(const std::string& name) {
  const char* dir = std::getenv("TRUSTFLY_SOURCE_DIR");
  if (dir == nullptr) throw std::runtime_error("TRUSTFLY_SOURCE_DIR is not set (ctest sets it)");
  return scenario::load_scenario(std::string(dir) + "/configs/scenarios/" + name + ".yaml");
}

double position_error_m(const StepRecord& row) {
  return (row.truth.position_ned_m - row.reference_position_ned_m).norm();
}

double max_position_error_m(const std::vector<StepRecord>& rows, double t0_s, double t1_s) {
  double worst = 0.0;
  for (const auto& r : rows) {
    if (r.time_s >= t0_s && r.time_s < t1_s) worst = std::max(worst, position_error_m(r));
  }
  return worst;
}

double max_attitude_error_rad(const std::vector<StepRecord>& rows, double t0_s, double t1_s) {
  double worst = 0.0;
  for (const auto& r : rows) {
    if (r.time_s >= t0_s && r.time_s < t1_s) worst = std::max(worst, r.attitude_error_angle_rad);
  }
  return worst;
}

}  // namespace tf::sim::test
