// `trustfly sim --fleet MANIFEST`: the manifest's fleet flown embedded (tf::deploy::
// run_fleet_embedded), each vehicle's tracking summary and the fleet metrics.
#include "sim_fleet.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "tf/core/json_text.hpp"
#include "tf/deploy/fleet_run.hpp"
#include "tf/deploy/manifest_loader.hpp"
#include "tf/sim/summary.hpp"

namespace tf::cli {

std::string fleet_vehicle_heading(const deploy::FleetVehicle& v, const std::string& controller, std::uint64_t seed) {
  const auto& o = v.offset_ned_m;
  return fmt::format("vehicle {} (controller {}, seed {}, offset [{}, {}, {}] m):\n", v.vehicle_id, controller, seed,
                     o[0], o[1], o[2]);
}

core::Json fleet_vehicle_json(const deploy::FleetVehicle& v, const std::string& controller, std::uint64_t seed,
                              const sim::ScenarioSpec& spec, const sim::ControllerSummary* summary) {
  core::Json j{{"vehicle_id", v.vehicle_id}, {"controller", controller}, {"seed", seed}, {"offset_ned_m", v.offset_ned_m}};
  j["summary"] = summary ? sim::summary_json(spec, {*summary}).at(0) : core::Json(nullptr);
  return j;
}

int run_fleet_sim(const FleetSimOptions& o) {
  deploy::LoadOptions lo;
  lo.cpu_count = std::max(1u, std::thread::hardware_concurrency());
  const deploy::Manifest m = deploy::load_manifest(o.manifest, lo);
  if (!m.fleet) throw std::invalid_argument(o.manifest + ": no 'vehicles:' (not a fleet manifest)");
  // The vehicles' scenario files go beside the results, or to a scratch directory.
  const bool scratch = o.out_dir.empty();
  const std::filesystem::path dir = scratch ? std::filesystem::temp_directory_path() /
                                                  ("trustfly-sim-fleet-" + std::to_string(::getpid()))
                                            : std::filesystem::path(o.out_dir);
  spdlog::info("fleet of {} vehicles from {} (scenario {})", m.fleet->vehicles.size(), o.manifest, m.scenario_path);
  deploy::FleetRun run;
  try {
    run = deploy::run_fleet_embedded(m, dir.string(), o.duration_s, o.jobs);
  } catch (...) {
    if (scratch) std::filesystem::remove_all(dir);
    throw;
  }
  if (scratch) std::filesystem::remove_all(dir);

  std::string text;
  core::Json vehicles = core::Json::array();
  std::vector<sim::ControllerSummary> flown;
  for (const auto& v : run.vehicles) {
    const sim::ControllerSummary& s = flown.emplace_back(sim::summarize(v.spec, v.controller, {v.result}));
    text += fleet_vehicle_heading(v.vehicle, v.controller, v.seed) + sim::format_table(v.spec, {s});
    vehicles.push_back(fleet_vehicle_json(v.vehicle, v.controller, v.seed, v.spec, &s));
  }
  text += sim::format_fleet_metrics(run.metrics);
  const core::Json json{{"vehicles", vehicles}, {"fleet", sim::fleet_metrics_json(run.metrics)}};
  std::fputs((o.json ? core::json_text(json) : text).c_str(), stdout);
  if (!o.out_dir.empty()) {
    std::ofstream(dir / "summary.json") << core::json_text(json);
    std::ofstream(dir / "summary.txt") << text;
  }
  return sim::flight_exit_code(flown);
}

}  // namespace tf::cli
