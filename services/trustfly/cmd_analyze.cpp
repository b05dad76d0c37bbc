// `trustfly analyze FILE --out DIR`: post-hoc analysis of a logged ESN flight (thesis 5.5).
//   1. decode the log (libs/runlog analysis_log): measured states, ESN weight snapshots, wrenches
//   2. rebuild the reservoir from the scenario's ESN configuration and the run seed, and
//      require the snapshots' reservoir_fingerprint (else: which run seed would match)
//   3. replay the measured states through it: every layer's states X^(l) (5.3)
//   4. ESP index per layer (5.13) over N_ic random initial states, with the trajectories
//      (Fig. 5.3)
//   5. t-SNE of the readout weights over time and of each layer's states, coloured by
//      the wind magnitude (Fig. 5.7)
//   6. CSVs, gnuplot PNGs (libs/report analysis_plot) and summary.txt in DIR
// --seed seeds every random choice of the analysis (t-SNE initialisation, ESP initial
// states): the same log and options give the same files.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "tf/report/analysis_outputs.hpp"
#include "tf/report/analysis_plot.hpp"
#include "commands.hpp"
#include "tf/analysis/esp_settling.hpp"
#include "tf/analysis/replay.hpp"
#include "tf/analysis/wind.hpp"
#include "tf/analysis/wind_neighbours.hpp"
#include "tf/esn/esp_trajectories.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/runlog/analysis_log.hpp"
#include "tf/sim/learning_controller.hpp"
#include "tf/tsne/tsne.hpp"

namespace tf::cli {
namespace {

struct AnalyzeOptions {
  std::string file;
  std::string out_dir;
  std::string scenario;
  std::optional<std::uint64_t> run_seed;
  std::uint64_t seed = 1;
  double perplexity = 30.0;
  int iterations = 1000;
  double theta = 0.5;
  int exact_max_points = 1000;
  std::string method = "auto";
  int initial_conditions = 10;
  int esp_unit = 0;
  std::string wind = "auto";
  double neighbour_exclusion_s = 1.0;
  bool no_plots = false;
};

tsne::Method parse_method(const std::string& text) {
  if (text == "auto") return tsne::Method::kAuto;
  if (text == "exact") return tsne::Method::kExact;
  if (text == "barnes-hut") return tsne::Method::kBarnesHut;
  throw std::invalid_argument("--method: expected auto, exact or barnes-hut; got '" + text + "'");
}

/// The reservoir configuration the scenario's `esn` controller flies with for a run seed:
/// built by the scenario's own controller factory, so it cannot drift from `trustfly sim`.
esn::ReservoirConfig reservoir_for_run(const sim::ScenarioSpec& spec, std::uint64_t run_seed) {
  if (!spec.controllers.make_for_run) throw std::runtime_error(spec.source_file + ": no controller factory");
  const auto controller = spec.controllers.make_for_run("esn", sim::ControllerContext{run_seed, spec.control_period_s});
  const auto* learning = dynamic_cast<const sim::LearningController*>(controller.get());
  if (!learning) throw std::runtime_error(spec.source_file + ": the 'esn' controller is not a learning controller");
  return learning->params().reservoir;
}

/// The reservoir that flew: the requested run seed, with a hint if another seed of the
/// scenario's range would match.
esn::DeepReservoir matching_reservoir(const sim::ScenarioSpec& spec, const analysis::FlightLog& log,
                                      std::uint64_t run_seed) {
  esn::DeepReservoir reservoir(reservoir_for_run(spec, run_seed));
  try {
    analysis::check_fingerprint(log, reservoir);
    return reservoir;
  } catch (const analysis::FingerprintMismatch& e) {
    const std::uint64_t wanted = log.snapshots.front().reservoir_fingerprint;
    const std::uint64_t last = spec.seed + std::max<std::uint32_t>(spec.seed_count, 100) - 1;
    std::string hint = "; no run seed in " + std::to_string(spec.seed) + ".." + std::to_string(last) + " of " +
                       spec.source_file + " matches either (another scenario, or changed esn settings?)";
    for (std::uint64_t s = spec.seed; s <= last; ++s) {
      if (esn::DeepReservoir(reservoir_for_run(spec, s)).fingerprint() == wanted) {
        hint = "; run seed " + std::to_string(s) + " of this scenario matches: pass --run-seed " + std::to_string(s);
        break;
      }
    }
    throw std::runtime_error(std::string(e.what()) + " for run seed " + std::to_string(run_seed) + hint);
  }
}

/// t-SNE errors with the embedding named (e.g. too few snapshots for the perplexity).
[[noreturn]] void embed_failed(const std::string& name, Eigen::Index points, const std::exception& e) {
  throw std::runtime_error("t-SNE of " + name + " (" + std::to_string(points) + " points): " + e.what() +
                           " (see --perplexity)");
}
void embed_check(const std::string& name, int points, const tsne::TsneParams& params) {
  try {
    params.validate_for(points);
  } catch (const std::invalid_argument& e) {
    embed_failed(name, points, e);
  }
}
tsne::TsneResult embed(const std::string& name, const Eigen::MatrixXd& rows, const tsne::TsneParams& params) {
  try {
    return tsne::run_tsne(rows, params);
  } catch (const std::invalid_argument& e) {
    embed_failed(name, rows.rows(), e);
  }
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run(const AnalyzeOptions& o) {
  tsne::TsneParams tsne_params;
  tsne_params.perplexity = o.perplexity;
  tsne_params.iterations = o.iterations;
  tsne_params.exaggeration_iterations = std::min(tsne_params.exaggeration_iterations, o.iterations);
  tsne_params.momentum_switch_iteration = std::min(tsne_params.momentum_switch_iteration, o.iterations);
  tsne_params.kl_every = std::min(tsne_params.kl_every, o.iterations);
  tsne_params.theta = o.theta;
  tsne_params.exact_max_points = o.exact_max_points;
  tsne_params.method = parse_method(o.method);
  tsne_params.seed = o.seed;
  tsne_params.validate();
  esn::EspOptions esp_options;
  esp_options.initial_conditions = o.initial_conditions;
  esp_options.seed = o.seed;
  esp_options.validate();
  const analysis::WindMeasure wind_measure = analysis::parse_wind_measure(o.wind);

  // The scenario (its ESN configuration) and the run seed: as given, else from the log's
  // "trustfly_run" metadata, which trustfly sim --out and the logger under trustfly up record.
  std::optional<runlog::RunDescription> recorded;
  if (o.scenario.empty()) {
    recorded = runlog::read_run_description(o.file);
    if (!recorded)
      throw std::runtime_error(o.file + ": no trustfly_run metadata (scenario) in the log; pass --scenario FILE");
  }
  const sim::ScenarioSpec spec =
      recorded ? runlog::rebuild_scenario(*recorded, std::filesystem::path(o.out_dir) / "scenario", o.file)
               : scenario::load_scenario(o.scenario);
  const analysis::FlightLog log = runlog::read_analysis_log(o.file, spec.vehicle_id);
  if (log.measured.empty()) {
    throw std::runtime_error(o.file + ": trustfly/state/measured: no samples for vehicle " +
                             std::to_string(spec.vehicle_id));
  }
  const std::uint64_t run_seed = o.run_seed.value_or(recorded ? recorded->seed : spec.seed);
  const esn::DeepReservoir reservoir = matching_reservoir(spec, log, run_seed);
  const Eigen::MatrixXd inputs = analysis::reservoir_inputs(log);
  const std::vector<Eigen::MatrixXd> states = analysis::layer_states(reservoir, inputs);
  const analysis::WindSeries wind = analysis::wind_series(log, wind_measure);
  // Fail before the long part if an embedding has too few points for the perplexity.
  const auto washout = static_cast<Eigen::Index>(reservoir.config().washout_steps);
  embed_check("the readout weights", static_cast<int>(log.snapshots.size()), tsne_params);
  embed_check("the layer states", static_cast<int>(inputs.cols() - washout), tsne_params);

  const std::filesystem::path out(o.out_dir);
  std::filesystem::create_directories(out);
  const std::uint64_t first_step = log.measured.front().step;

  // ESP (5.13) and Fig. 5.3.
  auto t0 = std::chrono::steady_clock::now();
  const esn::EspTrajectories esp = esn::esp_trajectories(reservoir, inputs, esp_options, o.esp_unit);
  const double esp_seconds = seconds_since(t0);
  report::write_esp_index_csv(out / "esp_index.csv", esp.report);
  // Fig. 5.3 zoom: up to twice the time the distances need to fall below 1e-6 of their
  // start (at least 1 s), or the whole run if they never do.
  const double t0_s = log.measured_time_s.front();
  double settled_s = log.measured_time_s.back();
  if (const auto t = analysis::esp_settling_time_s(esp, log.measured_time_s, 1e-6)) {
    settled_s = std::min(settled_s, t0_s + std::max(1.0, 2.0 * (*t - t0_s)));
  }
  std::vector<report::analysis_plot::EspPanel> esp_panels;
  for (int l = 0; l < reservoir.layer_count(); ++l) {
    const std::string csv = "esp_layer" + std::to_string(l + 1) + ".csv";
    report::write_esp_layer_csv(out / csv, esp, l, first_step, log.measured_time_s);
    char title[96];
    std::snprintf(title, sizeof title, "layer %d, ESPI %.3g, rho %.3g", l + 1,
                  esp.report.index_per_layer[static_cast<std::size_t>(l)],
                  esp.report.spectral_radius_per_layer[static_cast<std::size_t>(l)]);
    esp_panels.push_back({csv, title, o.initial_conditions + 1});
  }

  // Fig. 5.7 (a): the readout weights over time, one point per snapshot.
  std::vector<report::EmbeddingTable> tables;
  const analysis::ReadoutSeries readout = analysis::readout_series(log);
  {
    report::EmbeddingTable t;
    t.name = "readout";
    t.step = readout.step;
    t.sim_time_s = readout.sim_time_s;
    t.version = readout.version;
    for (const std::uint64_t s : readout.step) t.wind.push_back(wind.at(s));
    t0 = std::chrono::steady_clock::now();
    t.result = embed("the readout weights", readout.rows, tsne_params);
    t.seconds = seconds_since(t0);
    tables.push_back(std::move(t));
  }
  // Fig. 5.7 (b)-(f): each layer's states, one point per step after the washout (the
  // states before it still remember the zero initial state).
  for (int l = 0; l < reservoir.layer_count(); ++l) {
    report::EmbeddingTable t;
    t.name = "layer" + std::to_string(l + 1);
    const Eigen::MatrixXd& x = states[static_cast<std::size_t>(l)];
    for (Eigen::Index k = washout; k < x.rows(); ++k) {
      t.step.push_back(log.measured[static_cast<std::size_t>(k)].step);
      t.sim_time_s.push_back(log.measured_time_s[static_cast<std::size_t>(k)]);
      t.wind.push_back(wind.at(t.step.back()));
    }
    t0 = std::chrono::steady_clock::now();
    t.result = embed("the states of " + t.name, x.bottomRows(x.rows() - washout), tsne_params);
    t.seconds = seconds_since(t0);
    tables.push_back(std::move(t));
  }
  std::vector<report::analysis_plot::ScatterPanel> panels;
  for (const report::EmbeddingTable& t : tables) {
    const std::string csv = "tsne_" + t.name + ".csv";
    const report::EmbeddingColumns c = report::write_embedding_csv(out / csv, t, wind);
    const std::string title = t.name == "readout" ? "(a) readout weights W_{out} over time"
                                                  : "(" + std::string(1, static_cast<char>('a' + panels.size())) +
                                                        ") reservoir states, " + t.name;
    panels.push_back({csv, title, c.x, c.y, c.colour});
  }
  report::write_kl_csv(out / "tsne_kl.csv", tables);

  std::ostringstream summary;
  summary << "log:        " << o.file << " (" << log.measured.size() << " measured states, " << log.snapshots.size()
          << " weight snapshots, " << log.disturbances.size() << " wrenches)\n"
          << "scenario:   " << (recorded ? spec.name + " (from the log's metadata)" : o.scenario) << ", run seed " << run_seed << ", reservoir fingerprint "
          << analysis::hex_fingerprint(reservoir.fingerprint()) << " (matches the snapshots)\n"
          << "wind:       " << wind.label << " [" << wind.column << "]"
          << (wind.components.empty() ? "" : " from components " + wind.components) << "\n"
          << "analysis seed " << o.seed << ", perplexity " << o.perplexity << ", " << o.iterations
          << " iterations, theta " << o.theta << "\n\n";
  char line[256];
  std::snprintf(line, sizeof line, "ESP index (5.13), N_ic = %d, N_w = %d, N = %d (%.3f s):\n",
                esp.report.initial_conditions, esp.report.washout_steps, esp.report.steps, esp_seconds);
  summary << line << "  layer  ESPI          spectral_radius\n";
  for (std::size_t l = 0; l < esp.report.index_per_layer.size(); ++l) {
    std::snprintf(line, sizeof line, "  %5zu  %-12.6g  %.6g\n", l + 1, esp.report.index_per_layer[l],
                  esp.report.spectral_radius_per_layer[l]);
    summary << line;
  }
  summary << "\nt-SNE (Fig. 5.7); wind_nn_ratio = mean |wind - wind of the nearest embedded point more than "
          << o.neighbour_exclusion_s << " s away| / mean |wind difference| of all pairs (0: grouped by wind, ~1: not):\n"
          << "  embedding  points  dims  method      KL        wind_nn_ratio  seconds\n";
  for (const report::EmbeddingTable& t : tables) {
    const analysis::WindNeighbourScore score =
        analysis::wind_neighbour_score(t.result.embedding, t.wind, t.sim_time_s, o.neighbour_exclusion_s);
    std::snprintf(line, sizeof line, "  %-9s  %6zu  %4d  %-10s  %-8.4f  %-13.3f  %.3f\n", t.name.c_str(),
                  t.step.size(), t.result.input_dims, tsne::to_string(t.result.method), t.result.final_kl, score.ratio,
                  t.seconds);
    summary << line;
  }
  if (!o.no_plots) {
    report::analysis_plot::run_gnuplot(out, "esp_trajectories.gp", report::analysis_plot::esp_script("esp_trajectories.png", esp_panels, o.esp_unit,
                                                                        t0_s, settled_s));
    report::analysis_plot::run_gnuplot(out, "tsne.gp", report::analysis_plot::scatter_script("tsne.png", panels, wind.label));
    for (const report::analysis_plot::ScatterPanel& p : panels) {
      const std::string stem = p.csv.substr(0, p.csv.size() - 4);
      report::analysis_plot::run_gnuplot(out, stem + ".gp", report::analysis_plot::scatter_script(stem + ".png", {p}, wind.label));
    }
    summary << "\nplots: esp_trajectories.png, tsne.png, tsne_<embedding>.png (gnuplot scripts beside them)\n";
  }
  {
    std::ofstream file(out / "summary.txt");
    file << summary.str();
    if (!file) throw std::runtime_error("cannot write " + (out / "summary.txt").string());
  }
  std::fputs(summary.str().c_str(), stdout);
  return 0;
}

}  // namespace

void register_analyze(CLI::App& app, Action& action) {
  auto o = std::make_shared<AnalyzeOptions>();
  auto* cmd = app.add_subcommand(
      "analyze", "post-hoc ESN analysis of a log: ESP index per layer (5.13, Fig. 5.3), t-SNE of readout weights and "
                 "layer states by wind (Fig. 5.7)");
  cmd->add_option("file", o->file, "MCAP log of an esn flight")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out_dir, "output directory (CSV, PNG, summary.txt)")->required();
  cmd->add_option("--scenario", o->scenario,
                  "the scenario the log was flown with (its esn settings); default: the log's trustfly_run metadata");
  cmd->add_option("--run-seed", o->run_seed, "run seed of the flight (default: the scenario's 'seed')");
  cmd->add_option("--seed", o->seed, "seed of the analysis (t-SNE initialisation, ESP initial states)")
      ->capture_default_str();
  cmd->add_option("--perplexity", o->perplexity, "t-SNE perplexity")->capture_default_str();
  cmd->add_option("--iterations", o->iterations, "t-SNE iterations")->capture_default_str();
  cmd->add_option("--theta", o->theta, "Barnes-Hut opening angle")->capture_default_str();
  cmd->add_option("--method", o->method, "t-SNE method: auto, exact, barnes-hut")->capture_default_str();
  cmd->add_option("--exact-max-points", o->exact_max_points, "auto: exact t-SNE up to this many points")
      ->capture_default_str();
  cmd->add_option("--initial-conditions", o->initial_conditions, "N_ic of the ESP index (5.13)")->capture_default_str();
  cmd->add_option("--esp-unit", o->esp_unit, "reservoir unit whose trajectories esp_trajectories.png shows")
      ->capture_default_str();
  cmd->add_option("--wind", o->wind,
                  "colour by: auto (wind velocity if the log has one, else the force of 'wind' components, else the "
                  "lumped force), velocity, wind-force, force")
      ->capture_default_str();
  cmd->add_option("--neighbour-exclusion", o->neighbour_exclusion_s,
                  "s; wind_nn_ratio ignores embedded neighbours closer than this in time")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--no-plots", o->no_plots, "CSV and summary only (no gnuplot)");
  cmd->callback([&action, o] { action = [o] { return run(*o); }; });
}

}  // namespace tf::cli
