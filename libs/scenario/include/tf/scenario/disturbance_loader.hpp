#pragma once
// Scenario YAML -> disturbance values: the `disturbances:` sequence and the
// `ground_effect:` mapping. Every mapping declares its keys (typos are errors), every
// number is range-checked, and each parameter struct's validate() runs here, so a bad
// file fails at load time with "file:line:col: 'key.path': ..." instead of mid-run.
// The keys, units and ranges are listed in libs/disturbance/README.md ("Scenario keys").
#include <string_view>
#include <vector>

#include "tf/config/yaml_node.hpp"
#include "tf/disturbance/ground_effect.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::scenario {

/// `list` is the `disturbances:` sequence. Each element is a mapping with a unique,
/// non-empty `name`, a `type` (constant_wind, periodic_wind, step_gust, dryden,
/// constant_wrench, sinusoidal_wrench, gaussian_force) and that type's keys. Each
/// returned spec's make() builds a fresh source from a copy of the parsed parameters.
/// Throws config::ConfigError.
[[nodiscard]] std::vector<sim::DisturbanceSourceSpec> load_disturbances(const config::Node& list);

struct GroundEffectConfig {
  disturbance::GroundEffectParams params;
  /// Run-time model switches (simSetGroundEffect), strictly increasing in time.
  std::vector<sim::GroundEffectSwitch> switches;
};

/// `node` is the `ground_effect:` mapping. The rotor geometry for the Conyers fit comes
/// from the vehicle (`prop_radius_m`, `prop_spacing_m` = 2 x arm); the file may override
/// it with the same key names. Throws config::ConfigError.
[[nodiscard]] GroundEffectConfig load_ground_effect(const config::Node& node, double prop_radius_m,
                                                    double prop_spacing_m);

/// The scenario-file spelling of a model: "none", "cheeseman_bennett", "conyers".
[[nodiscard]] std::string_view ground_effect_model_name(disturbance::GroundEffectModel model);

}  // namespace tf::scenario
