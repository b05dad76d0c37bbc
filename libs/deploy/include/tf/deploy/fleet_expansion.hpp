#pragma once
// A fleet manifest -> the service set `trustfly up` starts (tf/deploy/fleet.hpp says why
// the set looks as it does). Pure: no processes and no files; the vehicles' scenario texts
// are returned for the launcher to write.
#include <cstdint>
#include <string>
#include <vector>

#include "tf/deploy/manifest.hpp"

namespace tf::deploy {

/// Whether the service serves every vehicle (started once in a fleet): the logger and
/// the viewer. The others (plant, disturbance, controller, learner, ...) serve one.
bool is_fleet_wide(const ServiceSpec& service);

/// A learner service of a fleet with `learners: shared`: started once, serving every
/// vehicle (trustfly-learner --vehicles).
bool is_shared_learner(const Manifest& m, const ServiceSpec& service);

/// A per-vehicle service's name in the expanded set: <name>-v<id>.
std::string vehicle_service_name(const std::string& template_name, std::uint32_t vehicle_id);

struct ScenarioFile {
  std::uint32_t vehicle_id = 0;
  std::string path;  ///< <scenario_dir>/vehicle-<id>.yaml
  std::string text;  ///< YAML (vehicle_scenario_yaml)
};

struct ExpandedFleet {
  /// The manifest with the fleet's services: per-vehicle copies vehicle by vehicle (in
  /// template order), then the fleet-wide ones. Its `fleet` stays set (for the summary).
  Manifest manifest;
  std::vector<ScenarioFile> scenarios;  ///< one per vehicle, to be written before the set starts
};

/// The fleet's service set. Requires m.fleet. Per-vehicle copies get their vehicle's
/// scenario file, seed, controller (--controller of the controller service) and cores,
/// `after:` names of per-vehicle services renamed to the same vehicle's copies, and the
/// template's name as their security identity. The logger is told how many plants end the
/// run (--stop-count N). With `learners: shared` each learner service is started once
/// under its own name, on the pattern <scenario_dir>/vehicle-{id}.yaml with `--vehicles`
/// (every vehicle's id) and `--vehicle-seed ID=SEED` for the vehicles with their own seed;
/// `after:` it means it to every vehicle, and it waits for every vehicle's copy of what
/// it names. Throws std::invalid_argument naming the entry if a vehicle's
/// `cpu:` names a service that is not in the template or is fleet-wide.
ExpandedFleet expand_fleet(const Manifest& m, const std::string& scenario_dir);

}  // namespace tf::deploy
