#include "tf/runlog/analysis_log.hpp"

#include "tf/sim/learning_controller.hpp"

namespace tf::runlog {

analysis::FlightLog analysis_log(const LoggedRun& run) {
  analysis::FlightLog out;
  out.source = run.file;
  out.snapshots = run.snapshots;
  for (std::size_t i = 0; i < run.rows.size(); ++i) {
    const sim::StepRecord& row = run.rows[i];
    const LoggedStep& logged = run.logged[i];
    if (logged.measured) {
      out.measured.push_back(sim::esn_state_sample(row.step, row.measured));
      out.measured_time_s.push_back(row.time_s);
    }
    if (logged.wrench) {
      analysis::LoggedDisturbance d;
      d.step = row.step;
      d.sim_time_s = row.time_s;
      d.force_ned_N = logged.wrench->total.force_ned_N;
      d.wind_velocity_ned_mps = logged.wrench->total.wind_velocity_ned_mps;
      for (const sim::WrenchComponent& c : logged.wrench->components) d.components.push_back({c.source, c.force_ned_N});
      out.disturbances.push_back(std::move(d));
    }
  }
  out.sort_and_check();
  return out;
}

analysis::FlightLog read_analysis_log(const std::filesystem::path& file, std::uint32_t vehicle_id) {
  return analysis_log(read_run_log(file.string(), vehicle_id));
}

}  // namespace tf::runlog
