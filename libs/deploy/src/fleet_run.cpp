#include "tf/deploy/fleet_run.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "tf/deploy/executables.hpp"
#include "tf/deploy/fleet_expansion.hpp"
#include "tf/scenario/scenario_loader.hpp"

namespace tf::deploy {

void write_scenario_files(const std::vector<ScenarioFile>& files) {
  for (const auto& file : files) {
    std::ofstream out(file.path);
    out << file.text;
    if (!out) throw std::runtime_error("cannot write the vehicle's scenario file " + file.path);
  }
}

std::string vehicle_controller(const Manifest& m, const FleetVehicle& v, const sim::ScenarioSpec& spec) {
  if (v.controller) return *v.controller;
  for (const auto& s : m.services) {
    if (s.executable != kControllerExecutable) continue;
    for (std::size_t i = 0; i + 1 < s.args.size(); ++i)
      if (s.args[i] == "--controller") return s.args[i + 1];
  }
  return spec.controllers.default_controller;
}

FleetRun run_fleet_embedded(const Manifest& m, const std::string& scenario_dir, std::optional<double> duration_s,
                            unsigned jobs) {
  const ExpandedFleet expanded = expand_fleet(m, scenario_dir);
  std::filesystem::create_directories(scenario_dir);
  FleetRun run;
  write_scenario_files(expanded.scenarios);
  for (std::size_t i = 0; i < expanded.scenarios.size(); ++i) {
    const ScenarioFile& file = expanded.scenarios[i];
    VehicleRun v;
    v.vehicle = m.fleet->vehicles[i];
    v.scenario_file = file.path;
    v.spec = scenario::load_scenario(file.path);
    const auto duration = duration_s ? duration_s : m.duration_s;
    if (duration) v.spec.duration_s = *duration;
    v.controller = vehicle_controller(m, v.vehicle, v.spec);
    v.seed = v.vehicle.seed.value_or(m.seed.value_or(v.spec.seed));
    run.vehicles.push_back(std::move(v));
  }
  // Vehicles are independent runs: spread them over the cores, each deterministic alone.
  std::vector<std::string> errors(run.vehicles.size());
  const unsigned workers = std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(run.vehicles.size())));
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < workers; ++w) {
    pool.emplace_back([&, w] {
      for (std::size_t i = w; i < run.vehicles.size(); i += workers) {
        VehicleRun& v = run.vehicles[i];
        try {
          v.result = sim::run_embedded(v.spec, v.controller, v.seed);
        } catch (const std::exception& e) {
          errors[i] = "vehicle " + std::to_string(v.vehicle.vehicle_id) + ": " + e.what();
        }
      }
    });
  }
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (!e.empty()) throw std::runtime_error(e);
  run.metrics = sim::fleet_metrics(vehicle_tracks(run.vehicles), m.fleet->near_miss_radius_m);
  return run;
}

std::vector<sim::VehicleTrack> vehicle_tracks(const std::vector<VehicleRun>& runs) {
  std::vector<sim::VehicleTrack> tracks;
  for (const auto& v : runs) {
    sim::VehicleTrack t;
    t.vehicle_id = v.vehicle.vehicle_id;
    for (const auto& row : v.result.rows) {
      // A diverged vehicle's track ends where it stopped being finite (its summary says so).
      if (!row.truth.position_ned_m.allFinite()) break;
      t.time_s.push_back(row.time_s);
      t.position_ned_m.push_back(row.truth.position_ned_m);
    }
    tracks.push_back(std::move(t));
  }
  return tracks;
}

}  // namespace tf::deploy
