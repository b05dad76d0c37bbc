#include "tf/report/fleet_overview.hpp"

#include <cstdio>
#include <stdexcept>

#include "tf/plot/table.hpp"

namespace tf::report {
namespace {

namespace fs = std::filesystem;

std::string errors_text(const std::vector<VehicleErrors>& rows) {
  std::string out;
  char line[320];
  std::snprintf(line, sizeof line, "%-8s %-16s %7s  %-26s %-26s %10s %10s\n", "vehicle", "controller", "steps",
                "MAE n/e/d [m]", "RMSE n/e/d [m]", "max |e| m", "final |e| m");
  out += line;
  for (const auto& v : rows) {
    const auto& s = v.summary;
    char mae[64], rmse[64];
    std::snprintf(mae, sizeof mae, "%.4f/%.4f/%.4f", s.mae_m[0], s.mae_m[1], s.mae_m[2]);
    std::snprintf(rmse, sizeof rmse, "%.4f/%.4f/%.4f", s.rmse_m[0], s.rmse_m[1], s.rmse_m[2]);
    std::snprintf(line, sizeof line, "%-8u %-16s %7llu  %-26s %-26s %10.4f %10.4f\n", v.vehicle_id,
                  v.controller.c_str(), static_cast<unsigned long long>(s.steps), mae, rmse, s.max_error_m,
                  s.final_error_m);
    out += line;
  }
  return out;
}

}  // namespace

sim::VehicleTrack vehicle_track(const runlog::LoggedRun& run) {
  sim::VehicleTrack t;
  t.vehicle_id = run.vehicle_id;
  for (const auto& r : run.rows) {
    t.time_s.push_back(r.time_s);
    t.position_ned_m.push_back(r.truth.position_ned_m);
  }
  return t;
}

FleetOverview plan_fleet_overview(const std::vector<runlog::LoggedRun>& runs, std::vector<VehicleErrors> errors,
                                  double near_miss_radius_m, const fs::path& out_dir) {
  if (errors.size() != runs.size()) throw std::invalid_argument("plan_fleet_overview: one error row per run expected");
  FleetOverview out;
  plot::Figure top;
  top.title = "every vehicle: flown track (solid) and reference (dashed), top view";
  top.height_px = 800;
  plot::Panel plane;
  plane.title = "north-east plane (north up)";
  plane.x_label = "east [m]";
  plane.y_label = "north [m]";
  plane.equal_axes = true;
  std::vector<sim::VehicleTrack> tracks;
  std::string without_reference;
  for (const auto& run : runs) {
    const bool reference = run.reference != runlog::ReferenceSource::kNone;
    plot::Table t({"time_s", "p_n_m", "p_e_m", "ref_n_m", "ref_e_m"});
    for (const auto& r : run.rows)
      t.add_row({r.time_s, r.truth.position_ned_m[0], r.truth.position_ned_m[1], r.reference_position_ned_m[0],
                 r.reference_position_ned_m[1]});
    const std::string name = "fleet_tracks_v" + std::to_string(run.vehicle_id) + ".csv";
    t.write_csv(out_dir / name);
    out.plan.tables.push_back(name);
    const std::string v = "vehicle " + std::to_string(run.vehicle_id);
    plane.series.push_back(plot::Series::of(t, out_dir / name, "p_e_m", "p_n_m", v));
    if (reference) {
      auto ref = plot::Series::of(t, out_dir / name, "ref_e_m", "ref_n_m", v + " reference");
      ref.dashed = true;
      plane.series.push_back(ref);
    } else {
      without_reference += (without_reference.empty() ? "" : ", ") + std::to_string(run.vehicle_id);
    }
    tracks.push_back(vehicle_track(run));
  }
  top.panels.push_back(plane);
  out.plan.figures.push_back(
      {"fleet_top_view.png",
       "Top view of the fleet: each vehicle's true track and its reference (north against east, equal axes)" +
           (without_reference.empty() ? std::string(".")
                                      : "; no reference in the log for vehicle(s) " + without_reference + "."),
       top});

  plot::Table e({"vehicle_id", "steps", "mae_n_m", "mae_e_m", "mae_d_m", "rmse_n_m", "rmse_e_m", "rmse_d_m",
                 "max_error_m", "final_error_m"});
  for (const auto& v : errors) {
    const auto& s = v.summary;
    e.add_row({static_cast<double>(v.vehicle_id), static_cast<double>(s.steps), s.mae_m[0], s.mae_m[1], s.mae_m[2],
               s.rmse_m[0], s.rmse_m[1], s.rmse_m[2], s.max_error_m, s.final_error_m});
  }
  e.write_csv(out_dir / "fleet_errors.csv");
  out.plan.tables.push_back("fleet_errors.csv");
  out.metrics = sim::fleet_metrics(tracks, near_miss_radius_m);
  out.errors_table = errors_text(errors);
  out.vehicles = std::move(errors);
  return out;
}

}  // namespace tf::report
