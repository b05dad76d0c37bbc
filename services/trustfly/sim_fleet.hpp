#pragma once
// `trustfly sim --fleet MANIFEST` (sim_fleet.cpp), and the per-vehicle lines that it and
// `trustfly up` on a fleet print alike.
#include <optional>
#include <string>

#include "tf/core/json_text.hpp"
#include "tf/deploy/fleet.hpp"
#include "tf/sim/summary.hpp"

namespace tf::cli {

struct FleetSimOptions {
  std::string manifest;
  std::optional<double> duration_s;
  std::string out_dir;  ///< the vehicles' scenario files and the summary; empty: none kept
  bool json = false;
  unsigned jobs = 1;
};

/// "vehicle 2 (controller esn, seed 2, offset [0, 5, 0] m):\n"
std::string fleet_vehicle_heading(const deploy::FleetVehicle& v, const std::string& controller, std::uint64_t seed);
/// {"vehicle_id","controller","seed","offset_ned_m","summary"} ("summary": the row of
/// `trustfly sim --json`, null when the vehicle sent no state).
core::Json fleet_vehicle_json(const deploy::FleetVehicle& v, const std::string& controller, std::uint64_t seed,
                              const sim::ScenarioSpec& spec, const sim::ControllerSummary* summary);

/// Prints each vehicle's summary and the fleet metrics; 3 if a vehicle diverged.
int run_fleet_sim(const FleetSimOptions& options);

}  // namespace tf::cli
