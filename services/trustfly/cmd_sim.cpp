// `trustfly sim SCENARIO`: the embedded batch runner (one process, no DDS). Flies the
// scenario with each named controller over the scenario's seeds and prints the
// tracking metrics (mean and std over seeds), beside published results if the scenario
// lists any. With --out, each run also goes to an MCAP log in the logger's format
// (services/common run_log.hpp): DIR/run.mcap for one run, DIR/<controller>_seed<S>.mcap
// beside each CSV for several.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "sim_fleet.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/runlog/writer.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/sim/span_metrics.hpp"
#include "tf/sim/summary.hpp"
#include "tf/service/cli_checks.hpp"

namespace tf::cli {
namespace {

using sim::ControllerSummary;
using sim::format_json;
using sim::format_table;
using sim::summarize;

struct SimOptions {
  std::string scenario;
  std::vector<std::string> controllers;
  std::optional<std::uint32_t> seeds;
  std::optional<std::uint64_t> seed;
  bool json = false;
  std::string out_dir;
  std::string trace_path;
  std::optional<double> duration_s;
  unsigned jobs = 0;
  std::string model_path;  ///< --model: the `fnn` controller's model file
  std::string state_source;  ///< --state-source: truth | measured | estimated
  std::string readout_model_path;  ///< --readout-model: the `esn-offline` controller's frozen readout
  std::string fleet_manifest;  ///< --fleet: fly this manifest's vehicles instead (sim_fleet.hpp)
};

/// Where the MCAP log of one run goes (empty: none).
using LogPathOf = std::function<std::filesystem::path(std::uint64_t seed)>;

std::vector<sim::RunResult> run_seeds(const sim::ScenarioSpec& spec, const std::string& controller,
                                      std::uint64_t first_seed, std::uint32_t count, unsigned jobs,
                                      const std::string& scenario_file, const LogPathOf& log_path_of,
                                      sim::KeepRows keep_rows) {
  std::vector<sim::RunResult> results(count);
  std::vector<std::string> errors(count);
  // Seeds are independent runs: spread them over the cores, each deterministic on its own.
  const unsigned workers = std::max(1u, std::min<unsigned>(jobs, count));
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < workers; ++w) {
    pool.emplace_back([&, w] {
      for (std::uint32_t i = w; i < count; i += workers) {
        try {
          const std::uint64_t seed = first_seed + i;
          const std::filesystem::path log_path = log_path_of ? log_path_of(seed) : std::filesystem::path();
          if (log_path.empty()) {
            results[i] = sim::run_embedded(spec, controller, seed, nullptr, keep_rows);
          } else {
            runlog::RunLogWriter log(log_path, runlog::describe_run(scenario_file, spec, controller, seed));
            results[i] = sim::run_embedded(spec, controller, seed, &log, keep_rows);
            log.finish();
          }
        } catch (const std::exception& e) {
          errors[i] = e.what();
        }
      }
    });
  }
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (!e.empty()) throw std::runtime_error(controller + ": " + e);
  return results;
}

int run(const SimOptions& o) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (!o.fleet_manifest.empty() && !o.scenario.empty())
    throw std::invalid_argument("trustfly sim --fleet flies the manifest's scenario; give no scenario file");
  if (!o.fleet_manifest.empty())
    return run_fleet_sim({o.fleet_manifest, o.duration_s, o.out_dir, o.json, o.jobs > 0 ? o.jobs : cores});
  if (o.scenario.empty()) throw std::invalid_argument("trustfly sim: give a scenario file (or --fleet MANIFEST)");
  sim::ScenarioSpec spec = scenario::load_scenario(o.scenario);
  if (o.duration_s) spec.duration_s = *o.duration_s;
  if (!o.model_path.empty()) spec.controllers.residual_model_path = o.model_path;
  if (!o.state_source.empty()) {
    spec.state_source = o.state_source == "truth"      ? sim::StateSource::kTruth
                        : o.state_source == "measured" ? sim::StateSource::kMeasured
                                                       : sim::StateSource::kEstimated;
    if (spec.state_source == sim::StateSource::kEstimated && !spec.sensor_suite)
      throw std::invalid_argument("--state-source estimated: scenario '" + spec.name + "' has no sensor_suite");
  }
  if (!o.readout_model_path.empty()) spec.controllers.offline_readout_path = o.readout_model_path;
  const std::uint32_t seeds = o.seeds.value_or(spec.seed_count);
  const std::uint64_t first_seed = o.seed.value_or(spec.seed);
  std::vector<std::string> controllers = o.controllers;
  if (controllers.empty()) controllers.push_back(spec.controllers.default_controller);
  if (!o.trace_path.empty() && (controllers.size() != 1 || seeds != 1))
    throw std::invalid_argument("--trace needs exactly one controller and one seed");
  const unsigned jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());

  if (!o.out_dir.empty()) std::filesystem::create_directories(o.out_dir);
  std::vector<ControllerSummary> summaries;
  std::vector<sim::SpanMae> spans;  // the scenario's report_spans, per controller
  for (const auto& controller : controllers) {
    spdlog::info("scenario '{}' ({}): controller {}, seeds {}..{}, {} steps of {} s", spec.name, o.scenario,
                 controller, first_seed, first_seed + seeds - 1, spec.step_count(), spec.control_period_s);
    LogPathOf log_path_of;
    if (!o.out_dir.empty()) {
      const bool single = controllers.size() == 1 && seeds == 1;
      log_path_of = [&o, single, &controller](std::uint64_t seed) {
        return std::filesystem::path(o.out_dir) /
               (single ? std::string("run.mcap") : controller + "_seed" + std::to_string(seed) + ".mcap");
      };
    }
    // Rows only where something reads them: the CSV (--out), the trace, the span table.
    const bool rows_needed = !o.out_dir.empty() || !o.trace_path.empty() || !spec.report_spans.empty();
    const auto results = run_seeds(spec, controller, first_seed, seeds, jobs, o.scenario, log_path_of,
                                   rows_needed ? sim::KeepRows::kAll : sim::KeepRows::kNone);
    if (!o.trace_path.empty()) {
      std::ofstream out(o.trace_path);
      sim::write_exact_trace(out, results.front().rows);
      if (!out) throw std::runtime_error("cannot write " + o.trace_path);
    }
    summaries.push_back(summarize(spec, controller, results));
    if (!spec.report_spans.empty()) spans.push_back(sim::span_mae(spec.report_spans, controller, results));
    const auto& s = summaries.back();
    spdlog::info("controller {}: MAE [{:.4f}, {:.4f}, {:.4f}] m, {:.1f} simulated s per wall s", controller,
                 s.mae_m[0], s.mae_m[1], s.mae_m[2], s.realtime_factor);
    if (!o.out_dir.empty()) {
      for (const auto& r : results) {
        const auto file = std::filesystem::path(o.out_dir) / (controller + "_seed" + std::to_string(r.seed) + ".csv");
        std::ofstream out(file);
        sim::write_csv(out, r.rows);
        if (!out) throw std::runtime_error("cannot write " + file.string());
      }
      spdlog::info("wrote {} CSV file(s) and MCAP log(s) to {}", results.size(), o.out_dir);
    }
  }
  const std::string json = format_json(spec, summaries, spans);
  const std::string span_text = spans.empty() ? "" : sim::format_span_table(spec.report_spans, spans);
  std::fputs((o.json ? json : format_table(spec, summaries) + span_text).c_str(), stdout);
  if (!o.out_dir.empty()) {
    std::ofstream(std::filesystem::path(o.out_dir) / "summary.json") << json;
    std::ofstream(std::filesystem::path(o.out_dir) / "summary.txt") << format_table(spec, summaries) << span_text;
  }
  return sim::flight_exit_code(summaries);
}

}  // namespace

void register_sim(CLI::App& app, const GlobalOptions&, Action& action) {
  auto options = std::make_shared<SimOptions>();
  auto* cmd = app.add_subcommand("sim", "fly a scenario in one process (no DDS) and print tracking metrics");
  cmd->add_option("scenario", options->scenario, "scenario file (configs/scenarios/*.yaml); not with --fleet");
  cmd->add_option("--fleet", options->fleet_manifest,
                  "fly the fleet of this deploy manifest (its `vehicles:`, scenario and controller), each vehicle "
                  "as its `trustfly up` services fly it, and print per-vehicle and fleet metrics")
      ->check(CLI::ExistingFile);
  cmd->add_option("--controller", options->controllers,
                  "controller(s) to fly, comma separated: none, nominal, adaptive, logmap, esn, adaptive+esn, fnn, esn-offline "
                  "(default: the scenario's)")
      ->delimiter(',');
  cmd->add_option("--seeds", options->seeds, "number of seeds (default: the scenario's 'seeds')");
  cmd->add_option("--seed", options->seed, "first seed (default: the scenario's 'seed')")
      ->check(service::unsigned_integer());
  cmd->add_flag("--json", options->json, "print a JSON list, one object per controller (with its report_spans MAE and published results)");
  cmd->add_option("--out", options->out_dir, "write per-run CSV time series, MCAP logs (run.mcap for one run) and the summary to this directory");
  cmd->add_option("--trace", options->trace_path,
                  "write the exact (hex-float) trace of the run, as trustfly-plant --trace does (one controller, one seed)");
  cmd->add_option("--duration", options->duration_s, "override the scenario's duration, s")
      ->check(service::positive_number());
  cmd->add_option("--model", options->model_path,
                  "model file of the fnn controller (trustfly model train; default: controllers.fnn.model)");
  cmd->add_option("--state-source", options->state_source,
                  "what the controllers fly on, overriding the scenario's state_source (docs/estimation.md)")
      ->check(CLI::IsMember({"truth", "measured", "estimated"}));
  cmd->add_option("--readout-model", options->readout_model_path,
                  "frozen readout of the esn-offline controller (trustfly model train --kind esn-offline; default: "
                  "controllers.esn_offline.model)");
  cmd->add_option("--jobs", options->jobs, "worker threads for independent seeds (default: all cores)");
  cmd->callback([&action, options] { action = [options] { return run(*options); }; });
}

}  // namespace tf::cli
