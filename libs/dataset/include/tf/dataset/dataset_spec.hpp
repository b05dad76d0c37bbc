#pragma once
// A data-set file (configs/datasets/*.yaml, keys in docs/pinn.md): which scenario to fly
// (vehicle, drag, disturbances, ground effect, controller gains, rates), the pilot-like
// generator that replaces the scenario's trajectory, and how to sample the table.
#include <cstdint>
#include <string>

#include "tf/dataset/feature_table.hpp"
#include "tf/dataset/pilot_trajectory.hpp"
#include "tf/dataset/stick_trajectory.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::dataset {

struct DatasetSpec {
  std::string name;
  std::string source_file;
  std::string scenario_path;  ///< resolved relative to the data-set file
  std::string controller = "nominal";
  /// generator.type: `stick` (a manual pilot in a PX4-style position mode,
  /// StickTrajectory) or `waypoints` (minimum-snap legs between random waypoints,
  /// PilotTrajectory).
  enum class Generator { kWaypoints, kStick } generator_type = Generator::kStick;
  PilotTrajectoryParams generator;  ///< generator.type: waypoints
  StickPilotParams stick;           ///< generator.type: stick
  FeatureOptions features;

  /// The flight time of the selected generator, s.
  double duration_s() const;
  /// Scales the flight time (shorter flights for tests and reduced runs).
  void scale_duration(double factor);
};

/// Throws config::ConfigError naming file:line:column and the key.
DatasetSpec load_dataset_spec(const std::string& path);

struct GeneratedDataset {
  sim::ScenarioSpec scenario;  ///< the scenario as flown (trajectory and duration replaced)
  sim::RunResult run;
  FeatureTable table;
  double peak_reference_speed_mps = 0.0;
  double peak_flown_speed_mps = 0.0;
};

/// Flies the generated trajectory with the scenario's plant, disturbances and the named
/// controller in the embedded runner, and builds the (3.1) table. Deterministic in the
/// spec (generator seed, scenario seed).
GeneratedDataset generate_dataset(const DatasetSpec& spec);

}  // namespace tf::dataset
