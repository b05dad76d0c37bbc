#pragma once
// A scenario file (configs/scenarios/*.yaml, keys in docs/scenarios.md) -> ScenarioSpec.
#include <optional>
#include <string>

#include "tf/config/yaml_node.hpp"
#include "tf/scenario/loaders.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::scenario {

/// Loads and validates a scenario. `vehicle:` names a file in the vehicles/ directory
/// next to the scenario's directory (configs/vehicles/<name>.yaml), a path relative to
/// the scenario file or an absolute path; `vehicle_file`, when given, is loaded instead
/// (a recorded run's copy of its vehicle). Any problem throws config::ConfigError
/// naming file:line and key.
sim::ScenarioSpec load_scenario(const std::string& path, const std::optional<std::string>& vehicle_file = {});

/// The controllers: section (absent: defaults derived from the vehicle and the rate).
sim::ControllerSettings load_controllers(const std::optional<config::Node>& node,
                                         const dynamics::VehicleParams& vehicle, double control_period_s);

/// Resolves a vehicle reference relative to a scenario file.
std::string resolve_vehicle_path(const std::string& scenario_path, const std::string& vehicle);

}  // namespace tf::scenario
