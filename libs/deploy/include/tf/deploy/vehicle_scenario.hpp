#pragma once
// One vehicle's scenario of a fleet: the fleet's scenario file with the vehicle's id and
// its own shift of the whole flight (scenario key `offset_ned_m`: start position and
// trajectory). `trustfly up` writes one per vehicle into the run directory and starts that
// vehicle's services on it; `trustfly sim` and the tests load the same text, so each
// vehicle's distributed run and its embedded run fly the same numbers.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace tf::deploy {

struct VehicleScenario {
  std::uint32_t vehicle_id = 1;
  /// Added to the base scenario's own offset_ned_m (none: unchanged).
  std::optional<std::array<double, 3>> offset_ned_m;
};

/// The YAML text of `base_scenario_path` with the vehicle's keys set. The paths in it that
/// are relative to the base file (`vehicle:`, the fnn and esn_offline `model:`) are made
/// absolute: the text is written elsewhere.
/// Throws config::ConfigError if the base file cannot be read.
std::string vehicle_scenario_yaml(const std::string& base_scenario_path, const VehicleScenario& vehicle);

}  // namespace tf::deploy
