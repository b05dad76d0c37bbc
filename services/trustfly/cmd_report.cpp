// `trustfly report FILE --out DIR [--json]`: a run's MCAP log (trustfly-logger or
// `trustfly sim --out`) as the metrics table `trustfly sim` prints (computed by the same
// libs/sim code from the decoded rows), CSV tables, PNG plots (gnuplot, through
// libs/plot) and DIR/index.html showing them together. Topics missing from the log skip
// their plots with a note; a damaged file fails naming the file and offset.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <thread>
#include <fstream>
#include <memory>

#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "tf/report/esp.hpp"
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

int run(const ReportOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out_dir(o.out_dir);
  fs::create_directories(out_dir);
  const runlog::LoggedRun logged = runlog::read_run_log(o.file);
  if (!logged.has_truth)
    throw std::runtime_error(o.file + ": no samples on trustfly/state/true: the report compares the flown truth");
  const sim::ScenarioSpec spec =
      logged.run ? runlog::rebuild_scenario(*logged.run, out_dir / "scenario", o.file) : spec_from_rows(logged);
  const std::string controller = logged.controller.empty() ? "unknown" : logged.controller;

  sim::RunResult result;
  result.controller = controller;
  result.seed = logged.run ? logged.run->seed : 0;
  result.rows = logged.rows;
  result.metrics = sim::tracking_metrics(result.rows);
  // wall_time_s stays 0: a log does not say how fast the run was flown ("x real" 0).
  const std::vector<sim::ControllerSummary> summaries{sim::summarize(spec, controller, {result})};
  // The scenario's spans (5.6.4: in and out of the FNN's training distribution) as
  // `trustfly sim` prints them, below the table; the plots shade the same spans.
  std::vector<sim::SpanMae> spans;
  if (!spec.report_spans.empty()) spans.push_back(sim::span_mae(spec.report_spans, controller, {result}));
  const std::string table =
      sim::format_table(spec, summaries) + (spans.empty() ? "" : sim::format_span_table(spec.report_spans, spans));
  const std::string json = sim::format_json(spec, summaries, spans);
  write_text(out_dir / "summary.txt", table);
  write_text(out_dir / "summary.json", json);

  std::string esp_why_not;
  const auto esp = report::esp_index_of_run(spec, logged, esp_why_not);
  const report::ReportPlan plan = report::plan_report(logged, esp, esp_why_not, logged.run ? &spec : nullptr, out_dir);
  const std::string terminal = plot::png_terminal();
  // One gnuplot process per figure, as many at once as there are cores (gnuplot is
  // most of the report's time); the first failure is reported.
  {
    std::vector<std::future<void>> renders;
    const std::size_t parallel = std::max(1u, std::thread::hardware_concurrency());
    for (std::size_t i = 0; i < plan.figures.size(); ++i) {
      if (renders.size() >= parallel) renders[i - parallel].wait();
      const auto& f = plan.figures[i];
      renders.push_back(std::async(std::launch::async, [&f, &out_dir, &terminal] {
        plot::render(f.figure, out_dir / f.png, terminal);
      }));
    }
    for (auto& r : renders) r.get();
  }

  report::ReportPage page;
  page.title = "trustfly report: " + spec.name + " (" + controller + ")";
  page.source_file = o.file;
  page.metrics_table = table;
  if (logged.run)
    page.notes.push_back("scenario " + logged.run->scenario_file + " (copy in scenario/), seed " +
                         std::to_string(logged.run->seed) + ", controller " + logged.run->controller);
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
    page.notes.push_back(std::to_string(logged.other_vehicle_samples) + " samples of other vehicles not shown");
  write_text(out_dir / "index.html", report::index_html(page, plan));

  std::fputs((o.json ? json : table).c_str(), stdout);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info("report of {} ({} steps): {} figure(s), {} skipped, in {:.2f} s: {}", o.file, logged.rows.size(),
               plan.figures.size(), plan.skipped.size(), wall_s, (out_dir / "index.html").string());
  return summaries.front().all_finite ? 0 : 3;
}

}  // namespace

void register_report(CLI::App& app, Action& action) {
  auto options = std::make_shared<ReportOptions>();
  auto* cmd = app.add_subcommand("report", "metrics, CSV tables, PNG plots and index.html from a run's MCAP log");
  cmd->add_option("file", options->file, "MCAP log (trustfly-logger or trustfly sim --out)")->required();
  cmd->add_option("--out", options->out_dir, "output directory (created)")->required();
  cmd->add_flag("--json", options->json, "print the metrics as JSON (as trustfly sim --json)");
  cmd->callback([&action, options] { action = [options] { return run(*options); }; });
}

}  // namespace tf::cli
