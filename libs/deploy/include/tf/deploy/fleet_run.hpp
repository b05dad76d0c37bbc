#pragma once
// A fleet flown embedded (`trustfly sim --fleet MANIFEST`): every vehicle of the manifest's
// fleet in this process, each on exactly the scenario file its distributed services get
// (expand_fleet's texts, loaded back), so each vehicle's run equals its own lockstep run
// bit for bit. The vehicles are independent physically; the fleet metrics compare their
// true tracks.
#include <optional>
#include <string>
#include <vector>

#include "tf/deploy/fleet_expansion.hpp"
#include "tf/deploy/manifest.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/sim/fleet_metrics.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::deploy {

struct VehicleRun {
  FleetVehicle vehicle;
  std::string scenario_file;  ///< the vehicle's scenario (written by run_fleet_embedded)
  sim::ScenarioSpec spec;     ///< loaded from it (duration override applied)
  std::string controller;
  std::uint64_t seed = 0;
  sim::RunResult result;      ///< with every row
};

struct FleetRun {
  std::vector<VehicleRun> vehicles;  ///< in the manifest's order
  sim::FleetMetrics metrics;
};

/// Writes each vehicle's scenario file (its directory must exist); throws naming the file.
void write_scenario_files(const std::vector<ScenarioFile>& files);

/// The controller a vehicle flies: its own `controller:`, else the --controller of the
/// manifest's controller service, else the scenario's default.
std::string vehicle_controller(const Manifest& m, const FleetVehicle& v, const sim::ScenarioSpec& spec);

/// Writes each vehicle's scenario into `scenario_dir` and flies them (up to `jobs` at a
/// time). Requires m.fleet. Throws what the scenario loader or a run throws, naming the
/// vehicle.
FleetRun run_fleet_embedded(const Manifest& m, const std::string& scenario_dir, std::optional<double> duration_s,
                            unsigned jobs);

/// The vehicles' true tracks (for sim::fleet_metrics).
std::vector<sim::VehicleTrack> vehicle_tracks(const std::vector<VehicleRun>& runs);

}  // namespace tf::deploy
