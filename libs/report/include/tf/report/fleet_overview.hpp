#pragma once
// The fleet page of `trustfly report` on a log that holds several vehicles (one MCAP
// file per fleet): a top view (north-east plane, equal axes) of every vehicle's flown
// track and its reference, the per-vehicle error table (the metrics `trustfly sim`
// computes, from the same libs/sim code) and the fleet metrics (minimum separation,
// near-misses) over the logged true positions. Writes its CSV tables; no DDS, no gnuplot
// run here (the caller renders the figure).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tf/report/figures.hpp"
#include "tf/runlog/reader.hpp"
#include "tf/sim/fleet_metrics.hpp"
#include "tf/sim/summary.hpp"

namespace tf::report {

/// One vehicle's row of the error table.
struct VehicleErrors {
  std::uint32_t vehicle_id = 0;
  std::string controller;
  sim::ControllerSummary summary;  ///< one run: the vehicle's
  std::string page;                ///< its own report page, relative to the fleet page
};

struct FleetOverview {
  ReportPlan plan;  ///< the top view figure and the CSVs written
  std::vector<VehicleErrors> vehicles;
  sim::FleetMetrics metrics;
  std::string errors_table;  ///< aligned text, one row per vehicle
};

/// `runs` one per vehicle (runlog::read_fleet_log), `errors` their rows in the same
/// order. Writes fleet_tracks_v<id>.csv (time, true and reference north/east per step)
/// and fleet_errors.csv into out_dir.
FleetOverview plan_fleet_overview(const std::vector<runlog::LoggedRun>& runs, std::vector<VehicleErrors> errors,
                                  double near_miss_radius_m, const std::filesystem::path& out_dir);

/// The true-position track of a logged run, for sim::fleet_metrics.
sim::VehicleTrack vehicle_track(const runlog::LoggedRun& run);

}  // namespace tf::report
