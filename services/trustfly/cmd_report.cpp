// `trustfly report FILE --out DIR [--json] [--vehicle N]`: a run's MCAP log
// (trustfly-logger or `trustfly sim --out`) as the metrics table `trustfly sim` prints
// (computed by the same libs/sim code from the decoded rows), CSV tables, PNG plots
// (gnuplot, through libs/plot) and DIR/index.html showing them together. A fleet's log
// (several vehicles in one file) gives a fleet page (top view of every track, errors per
// vehicle, fleet metrics) and each vehicle's report in DIR/vehicle-<id>/; --vehicle N
// reports only that vehicle, as a one-vehicle log. Topics missing from the log skip
// their plots with a note; a damaged file fails naming the file and offset.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <thread>
#include <fstream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "tf/core/json_text.hpp"
#include "tf/deploy/fleet.hpp"
#include "tf/report/esp.hpp"
#include "tf/report/fleet_overview.hpp"
#include "tf/report/figures.hpp"
#include "tf/report/html.hpp"
#include "tf/plot/gnuplot.hpp"
#include "tf/runlog/reader.hpp"
#include "tf/sim/span_metrics.hpp"
#include "tf/sim/summary.hpp"

namespace tf::cli {
namespace {

namespace fs = std::filesystem;

struct ReportOptions {
  std::string file;
  std::string out_dir;
  bool json = false;
  std::optional<std::uint32_t> vehicle;  ///< only this vehicle of a fleet's log
  double near_miss_radius_m = deploy::Fleet{}.near_miss_radius_m;
};

/// Without recorded metadata (a logger file): the values the table prints, from the log.
sim::ScenarioSpec spec_from_rows(const runlog::LoggedRun& run) {
  sim::ScenarioSpec spec;
  spec.name = fs::path(run.file).stem().string();
  spec.source_file = run.file + ", no scenario metadata";
  spec.vehicle_id = run.vehicle_id;
  const double span_s = run.rows.back().time_s - run.rows.front().time_s;
  spec.duration_s = span_s;
  spec.control_period_s = run.rows.size() > 1 && span_s > 0 ? span_s / static_cast<double>(run.rows.size() - 1) : 1.0;
  return spec;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

/// One gnuplot process per figure, as many at once as there are cores (gnuplot is most
/// of the report's time); the first failure is reported.
void render_figures(const report::ReportPlan& plan, const fs::path& out_dir, const std::string& terminal) {
  std::vector<std::future<void>> renders;
  const std::size_t parallel = std::max(1u, std::thread::hardware_concurrency());
  for (std::size_t i = 0; i < plan.figures.size(); ++i) {
    if (renders.size() >= parallel) renders[i - parallel].wait();
    const auto& f = plan.figures[i];
    renders.push_back(
        std::async(std::launch::async, [&f, &out_dir, &terminal] { plot::render(f.figure, out_dir / f.png, terminal); }));
  }
  for (auto& r : renders) r.get();
}

/// One vehicle's report, as written into its directory.
struct VehicleReport {
  sim::ScenarioSpec spec;
  sim::ControllerSummary summary;
  std::vector<sim::SpanMae> spans;
  std::string table;
  std::size_t figures = 0, skipped = 0;
};

/// The report of one vehicle's run into out_dir: summary.txt/.json, CSVs, PNGs and
/// index.html. `fleet_note` (non-empty in a fleet's report) goes on the page.
VehicleReport report_vehicle(const std::string& file, const runlog::LoggedRun& logged, const fs::path& out_dir,
                             const std::string& terminal, const std::string& fleet_note) {
  fs::create_directories(out_dir);
  if (!logged.has_truth)
    throw std::runtime_error(file + ": no samples of vehicle " + std::to_string(logged.vehicle_id) +
                             " on trustfly/state/true: the report compares the flown truth");
  // The trustfly_run metadata describes one vehicle's scenario. A fleet's vehicles fly
  // the same scenario moved by their offsets (tf::deploy::vehicle_scenario_yaml): the
  // duration, period and inertia schedule hold for every vehicle, and each vehicle's
  // reference comes from its own samples; only the seed is the described vehicle's.
  VehicleReport r;
  r.spec = logged.run ? runlog::rebuild_scenario(*logged.run, out_dir / "scenario", file) : spec_from_rows(logged);
  r.spec.vehicle_id = logged.vehicle_id;
  const bool described = logged.run && logged.run->vehicle_id == logged.vehicle_id;
  const std::string controller = logged.controller.empty() ? "unknown" : logged.controller;

  sim::RunResult result;
  result.controller = controller;
  result.seed = described ? logged.run->seed : 0;
  result.rows = logged.rows;
  result.metrics = sim::tracking_metrics(result.rows);
  // wall_time_s stays 0: a log does not say how fast the run was flown ("x real" 0).
  r.summary = sim::summarize(r.spec, controller, {result});
  // The scenario's spans (5.6.4: in and out of the FNN's training distribution) as
  // `trustfly sim` prints them, below the table; the plots shade the same spans.
  if (!r.spec.report_spans.empty()) r.spans.push_back(sim::span_mae(r.spec.report_spans, controller, {result}));
  r.table = sim::format_table(r.spec, {r.summary}) +
            (r.spans.empty() ? "" : sim::format_span_table(r.spec.report_spans, r.spans));
  write_text(out_dir / "summary.txt", r.table);
  write_text(out_dir / "summary.json", sim::format_json(r.spec, {r.summary}, r.spans));

  std::string esp_why_not;
  std::optional<esn::EspReport> esp;
  if (logged.run && !described)
    esp_why_not = "the log's trustfly_run metadata describes vehicle " + std::to_string(logged.run->vehicle_id) +
                  ", not this vehicle's seed, so its reservoir cannot be rebuilt";
  else
    esp = report::esp_index_of_run(r.spec, logged, esp_why_not);
  const report::ReportPlan plan = report::plan_report(logged, esp, esp_why_not, logged.run ? &r.spec : nullptr, out_dir);
  render_figures(plan, out_dir, terminal);
  r.figures = plan.figures.size();
  r.skipped = plan.skipped.size();

  report::ReportPage page;
  page.title = "trustfly report: " + r.spec.name + " (" + controller + ")" +
               (fleet_note.empty() ? "" : ", vehicle " + std::to_string(logged.vehicle_id));
  page.source_file = file;
  page.metrics_table = r.table;
  if (!fleet_note.empty()) page.notes.push_back(fleet_note);
  if (described)
    page.notes.push_back("scenario " + logged.run->scenario_file + " (copy in scenario/), seed " +
                         std::to_string(logged.run->seed) + ", controller " + logged.run->controller);
  else if (logged.run)
    page.notes.push_back("scenario " + logged.run->scenario_file + " (copy in scenario/) as recorded for vehicle " +
                         std::to_string(logged.run->vehicle_id) + " (duration, period, inertia schedule), controller " +
                         controller);
  else
    page.notes.push_back("no trustfly_run metadata: scenario values (duration, period) taken from the log");
  page.notes.push_back(std::to_string(logged.rows.size()) + " steps of vehicle " + std::to_string(logged.vehicle_id));
  if (logged.rows.front().step > 0 || logged.missing_steps > 0)
    page.notes.push_back("incomplete log: first step " + std::to_string(logged.rows.front().step) + ", " +
                         std::to_string(logged.missing_steps) +
                         " step(s) missing in between; the metrics cover the logged steps only");
  if (logged.reference == runlog::ReferenceSource::kControllerStatus)
    page.notes.push_back("no trustfly/reference/setpoint: reference = measured position - controller position error");
  if (logged.other_vehicle_samples > 0)
    page.notes.push_back(std::to_string(logged.other_vehicle_samples) + " samples of other vehicles (" +
                         runlog::vehicle_list(logged.vehicles_in_file) + " in the file) not shown");
  write_text(out_dir / "index.html", report::index_html(page, plan));
  return r;
}

/// A log with several vehicles: each vehicle's report in out_dir/vehicle-<id>/, and the
/// fleet page (top view of every track, per-vehicle errors, fleet metrics) in out_dir.
int report_fleet(const ReportOptions& o, const std::vector<runlog::LoggedRun>& runs, const std::string& terminal,
                 const std::chrono::steady_clock::time_point start) {
  const fs::path out_dir(o.out_dir);
  std::vector<report::VehicleErrors> errors;
  std::vector<VehicleReport> reports;
  core::Json vehicles = core::Json::array();
  const std::string ids = runlog::vehicle_list(runs.front().vehicles_in_file);
  for (const auto& run : runs) {
    const std::string dir = "vehicle-" + std::to_string(run.vehicle_id);
    reports.push_back(report_vehicle(o.file, run, out_dir / dir, terminal,
                                     "vehicle " + std::to_string(run.vehicle_id) + " of the fleet in this log (vehicles " +
                                         ids + "); fleet page: ../index.html"));
    const auto& r = reports.back();
    errors.push_back({run.vehicle_id, r.summary.controller, r.summary, dir + "/index.html"});
    vehicles.push_back({{"vehicle_id", run.vehicle_id},
                        {"page", dir + "/index.html"},
                        {"summary", sim::summary_json(r.spec, {r.summary}, r.spans).at(0)}});
  }
  const report::FleetOverview overview =
      report::plan_fleet_overview(runs, std::move(errors), o.near_miss_radius_m, out_dir);
  render_figures(overview.plan, out_dir, terminal);
  const std::string fleet_text = sim::format_fleet_metrics(overview.metrics);
  const std::string table = "fleet report: " + reports.front().spec.name + ", " + std::to_string(runs.size()) +
                            " vehicles (" + ids + ")\n" + overview.errors_table + fleet_text;
  const std::string json =
      core::json_text({{"vehicles", std::move(vehicles)}, {"fleet", sim::fleet_metrics_json(overview.metrics)}});
  write_text(out_dir / "summary.txt", table);
  write_text(out_dir / "summary.json", json);

  report::FleetPage page;
  page.title = "trustfly fleet report: " + reports.front().spec.name + " (" + std::to_string(runs.size()) + " vehicles)";
  page.source_file = o.file;
  page.errors_table = overview.errors_table;
  page.fleet_metrics = fleet_text;
  page.notes.push_back("errors: true position minus reference, per vehicle, from the vehicle's own samples; " +
                       std::string("fleet metrics over the logged true positions (near-miss radius ") +
                       std::to_string(o.near_miss_radius_m) + " m, --near-miss-radius)");
  for (const auto& run : runs)
    if (run.rows.front().step > 0 || run.missing_steps > 0)
      page.notes.push_back("vehicle " + std::to_string(run.vehicle_id) + ": incomplete log (first step " +
                           std::to_string(run.rows.front().step) + ", " + std::to_string(run.missing_steps) +
                           " step(s) missing)");
  for (std::size_t i = 0; i < runs.size(); ++i)
    page.vehicles.push_back({overview.vehicles[i].page, "vehicle " + std::to_string(runs[i].vehicle_id) + " (" +
                                                            overview.vehicles[i].controller + ", " +
                                                            std::to_string(runs[i].rows.size()) + " steps)"});
  write_text(out_dir / "index.html", report::fleet_index_html(page, overview.plan));

  std::fputs((o.json ? json : table).c_str(), stdout);
  std::size_t figures = overview.plan.figures.size();
  bool finite = true;
  for (const auto& r : reports) {
    figures += r.figures;
    finite = finite && r.summary.all_finite;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info("fleet report of {} ({} vehicles): {} figure(s) in {:.2f} s: {}", o.file, runs.size(), figures, wall_s,
               (out_dir / "index.html").string());
  return finite ? 0 : 3;
}

int run(const ReportOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out_dir(o.out_dir);
  fs::create_directories(out_dir);
  std::vector<runlog::LoggedRun> runs;
  if (o.vehicle) {
    runs.push_back(runlog::read_run_log(o.file, *o.vehicle));
  } else {
    runs = runlog::read_fleet_log(o.file);
  }
  const std::string terminal = plot::png_terminal();
  if (runs.size() > 1) return report_fleet(o, runs, terminal, start);

  const runlog::LoggedRun& logged = runs.front();
  const VehicleReport r = report_vehicle(o.file, logged, out_dir, terminal, "");
  std::fputs((o.json ? sim::format_json(r.spec, {r.summary}, r.spans) : r.table).c_str(), stdout);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info("report of {} ({} steps): {} figure(s), {} skipped, in {:.2f} s: {}", o.file, logged.rows.size(),
               r.figures, r.skipped, wall_s, (out_dir / "index.html").string());
  return r.summary.all_finite ? 0 : 3;
}

}  // namespace

void register_report(CLI::App& app, Action& action) {
  auto options = std::make_shared<ReportOptions>();
  auto* cmd = app.add_subcommand("report", "metrics, CSV tables, PNG plots and index.html from a run's MCAP log");
  cmd->add_option("file", options->file, "MCAP log (trustfly-logger or trustfly sim --out)")->required();
  cmd->add_option("--out", options->out_dir, "output directory (created)")->required();
  cmd->add_flag("--json", options->json, "print the metrics as JSON (as trustfly sim --json)");
  cmd->add_option_function<std::uint32_t>(
      "--vehicle", [options](const std::uint32_t& id) { options->vehicle = id; },
      "only this vehicle of a fleet's log (default: every vehicle, a fleet page and one page each)");
  cmd->add_option("--near-miss-radius", options->near_miss_radius_m,
                  "fleet logs: two vehicles closer than this are a near-miss, m (a manifest's near_miss_radius_m)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->callback([&action, options] { action = [options] { return run(*options); }; });
}

}  // namespace tf::cli
