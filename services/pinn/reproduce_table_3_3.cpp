// `trustfly reproduce table-3.3 [--reduced]` (run as `trustfly-pinn reproduce ...`): the comparison and ablation grid of thesis
// Table 3.2 over several seeds on our D1/D2/D3 (flown by `trustfly dataset`'s code from
// configs/datasets/*.yaml), printed beside the thesis's Table 3.3 with the checks of its
// findings, plus the CCE plots of Figs. 3.2 and 3.8 and the training time per epoch.
//   full:     5 seeds x 300 epochs, every model (docs/pinn.md has the measured table)
//   --reduced 2 seeds x 20 epochs, flagged REDUCED in every output (CI)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "cce_plot.hpp"
#include "pinn_commands.hpp"
#include "tf/dataset/dataset_spec.hpp"
#include "tf/dataset/dataset_statistics.hpp"
#include "tf/dataset/table_csv.hpp"
#include "tf/pinn/linearized_model.hpp"
#include "tf/pinn/seeds_csv.hpp"
#include "tf/pinn/table_3_3.hpp"

namespace tf::cli {
namespace {

struct ReproduceOptions {
  std::string what;
  bool reduced = false;
  int seeds = 0;   // 0: 5 (full) or 2 (reduced)
  int epochs = 0;  // 0: 300 (full) or 20 (reduced)
  std::uint64_t first_seed = 1;
  std::string datasets_dir = "configs/datasets";
  std::string out = "runs/table-3.3";
  std::vector<int> models;
  int jobs = 1;
  double flight_scale = 1.0;
  double time_budget_min = 0.0;  // 0: none; else no training starts after this much wall time
  std::string lr_schedule = "constant";
  std::vector<std::string> from_seeds;  // non-empty: summarise these seeds files, train nothing
};

// The table and the findings of seeds already trained (several runs' table-3.3-seeds.csv).
int summarise_seeds(const ReproduceOptions& o) {
  const auto summaries = pinn::read_seeds_csv(o.from_seeds);
  std::ostringstream heading;
  heading << "Table 3.3 from";
  for (const auto& f : o.from_seeds) heading << ' ' << f;
  std::size_t fewest = 0, most = 0;
  bool any_learned = false;
  for (const auto& s : summaries)
    if (s.model.structure != pinn::Structure::kLinearized) {
      fewest = any_learned ? std::min(fewest, s.seeds.size()) : s.seeds.size();
      most = std::max(most, s.seeds.size());
      any_learned = true;
    }
  heading << ": " << fewest << " to " << most
          << " seeds per learned model (epochs, learning rate and data set as in the runs that wrote the files)"
          << (fewest < 5 ? "  ** REDUCED (fewer than 5 seeds) **" : "")
          << "\n|dy| = mean |y - y_hat| of the normalised rotor commands on the test split; dm in degrees";
  std::printf("%s", pinn::format_table_3_3(summaries, heading.str()).c_str());
  return 0;
}

int run_table_3_3(ReproduceOptions o) {
  if (!o.from_seeds.empty()) return summarise_seeds(o);
  if (o.seeds == 0) o.seeds = o.reduced ? 2 : 5;
  if (o.epochs == 0) o.epochs = o.reduced ? 20 : 300;
  if (o.seeds < 1 || o.epochs < 1 || o.jobs < 1)
    throw std::invalid_argument("--seeds, --epochs and --jobs must be >= 1");
  const bool flagged = o.reduced || o.seeds < 5 || o.epochs < 300 || o.flight_scale < 1.0;
  std::filesystem::create_directories(o.out);

  auto models = pinn::table_3_2_models();
  if (!o.models.empty())
    std::erase_if(models, [&](const pinn::GridModel& m) { return std::find(o.models.begin(), o.models.end(), m.id) == o.models.end(); });
  if (models.empty()) throw std::invalid_argument("--models: no model of Table 3.2 selected (ids 1..14)");

  // Fly the data sets the selected models need.
  std::map<std::string, dataset::FeatureTable> tables;
  dynamics::VehicleParams vehicle;
  for (const auto& m : models) {
    if (tables.count(m.dataset)) continue;
    auto spec = dataset::load_dataset_spec(o.datasets_dir + "/" + m.dataset + ".yaml");
    spec.scale_duration(o.flight_scale);
    const auto generated = dataset::generate_dataset(spec);
    vehicle = generated.scenario.vehicle;
    dataset::write_table_csv((std::filesystem::path(o.out) / (m.dataset + ".csv")).string(), generated.table);
    std::printf("%s: %zu samples, %zu features, peak speed %.2f m/s\n", m.dataset.c_str(), generated.table.rows(),
                generated.table.feature_count(), generated.peak_flown_speed_mps);
    // What the data contain (speeds, tilt, saturation, PCC of Fig. 3.2, affine fit).
    // The linearised model (3.2) on the whole table: how far the data are from (3.2).
    const auto linearized = pinn::evaluate(generated.table, pinn::linearized_model_predict(generated.table, vehicle),
                                           pinn::AxisScale::from_vehicle(vehicle));
    // And on the full-data test split (model 1's, the last 20 %), the rows the learned
    // models of the full data are tested on: the basis of the "10x below (3.2)" ratio on
    // every data set, not only D1 where the thesis lists (3.2).
    const auto& full = pinn::table_3_2_models().front();
    const auto test = pinn::chronological_split(generated.table, full.train_fraction, full.test_fraction).test;
    const auto linearized_test =
        pinn::evaluate(test, pinn::linearized_model_predict(test, vehicle), pinn::AxisScale::from_vehicle(vehicle));
    const auto statistics = dataset::format_statistics(dataset::dataset_statistics(generated.table)) +
                            "linearized_model_mean_abs_error " + std::to_string(linearized.mean_abs_error) + "\n" +
                            "linearized_model_test_split_mean_abs_error " +
                            std::to_string(linearized_test.mean_abs_error) + "\n";
    std::ofstream(std::filesystem::path(o.out) / (m.dataset + ".info.txt")) << statistics;
    std::string one_line = statistics;
    std::replace(one_line.begin(), one_line.end(), '\n', ' ');
    std::printf("  %s\n", one_line.c_str());
    tables.emplace(m.dataset, generated.table);
  }

  pinn::TrainOptions base;
  base.epochs = static_cast<std::uint32_t>(o.epochs);
  base.lambda.epochs = base.epochs;
  base.learning_rate_schedule =
      o.lr_schedule == "cosine" ? pinn::LearningRateSchedule::kCosine : pinn::LearningRateSchedule::kConstant;

  struct Job {
    std::size_t model;
    std::uint64_t seed;
  };
  // Seed-major order: every model's first seed, then every model's second, ... so a run
  // cut short by --time-budget-min still covers the whole grid with fewer seeds.
  std::vector<Job> jobs;
  for (int s = 0; s < o.seeds; ++s)
    for (std::size_t i = 0; i < models.size(); ++i) {
      // The linearised model has no randomness: one evaluation.
      if (s > 0 && models[i].structure == pinn::Structure::kLinearized) continue;
      jobs.push_back({i, o.first_seed + static_cast<std::uint64_t>(s)});
    }
  std::vector<std::vector<pinn::SeedResult>> results(models.size());
  std::vector<pinn::Split> splits;
  for (const auto& m : models) splits.push_back(pinn::chronological_split(tables.at(m.dataset), m.train_fraction, m.test_fraction));
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::string error;
  const auto started = std::chrono::steady_clock::now();
  std::atomic<bool> out_of_time{false};
  auto worker = [&] {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      const double elapsed_min =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / 60.0;
      if (o.time_budget_min > 0.0 && elapsed_min > o.time_budget_min) {
        out_of_time = true;
        break;
      }
      try {
        auto r = pinn::run_grid_model(models[jobs[j].model], splits[jobs[j].model], vehicle, base, jobs[j].seed);
        std::lock_guard lock(mutex);
        std::printf("[%zu/%zu] model %d seed %llu: |dy| %.3e dm %.2f %.2f %.2f deg\n", ++done, jobs.size(),
                    models[jobs[j].model].id, static_cast<unsigned long long>(jobs[j].seed), r.evaluation.mean_abs_error,
                    r.evaluation.axes[0].dm_deg, r.evaluation.axes[1].dm_deg, r.evaluation.axes[2].dm_deg);
        std::fflush(stdout);
        results[jobs[j].model].push_back(std::move(r));
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex);
        if (error.empty()) error = e.what();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < o.jobs; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (!error.empty()) throw std::runtime_error(error);

  std::vector<pinn::ModelSummary> summaries;
  std::vector<pinn::Split> kept_splits;
  int fewest_seeds = o.seeds;
  int most_seeds = 0;
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (models[i].structure != pinn::Structure::kLinearized) {
      fewest_seeds = std::min(fewest_seeds, static_cast<int>(results[i].size()));
      most_seeds = std::max(most_seeds, static_cast<int>(results[i].size()));
    }
    if (results[i].empty()) continue;  // not reached within --time-budget-min
    std::sort(results[i].begin(), results[i].end(), [](const auto& a, const auto& b) { return a.seed < b.seed; });
    auto s = pinn::summarize(models[i], results[i]);
    s.train_rows = splits[i].train.rows();
    s.test_rows = splits[i].test.rows();
    summaries.push_back(std::move(s));
    kept_splits.push_back(splits[i]);
  }
  splits = std::move(kept_splits);
  if (summaries.empty()) throw std::runtime_error("--time-budget-min: no training finished");
  std::ostringstream heading;
  heading << "Table 3.3 on trustfly data (" << o.datasets_dir << "): " << o.seeds << " seeds x " << o.epochs
          << " epochs, learning rate " << o.lr_schedule
          << (flagged || fewest_seeds < 5 ? "  ** REDUCED (fewer seeds/epochs/data than the full grid; not the documented result) **" : "")
          << (out_of_time ? "\n** PARTIAL: --time-budget-min " + std::to_string(o.time_budget_min) + " reached after " +
                                std::to_string(done.load()) + " of " + std::to_string(jobs.size()) +
                                " trainings; models have " + std::to_string(fewest_seeds) + " to " +
                                std::to_string(most_seeds) + " of " + std::to_string(o.seeds) + " seeds (the seeds column of table-3.3-seeds.csv) **"
                          : std::string())
          << "\n|dy| = mean |y - y_hat| of the normalised rotor commands on the test split; dm in degrees";
  const auto table = pinn::format_table_3_3(summaries, heading.str());
  std::printf("\n%s", table.c_str());
  std::ofstream(std::filesystem::path(o.out) / "table-3.3.txt") << table;

  {
    std::ofstream csv(std::filesystem::path(o.out) / "table-3.3-seeds.csv");
    pinn::write_seeds_csv(csv, summaries);
  }

  // Figs. 3.2 and 3.8 (first seed): the label CCEs of D1's test split, DNN vs PINN.
  auto summary_of = [&](int id) -> const pinn::ModelSummary* {
    for (const auto& s : summaries)
      if (s.model.id == id) return &s;
    return nullptr;
  };
  const auto out_path = [&](const char* name) { return (std::filesystem::path(o.out) / name).string(); };
  bool plots_ok = true;
  if (const auto* m2 = summary_of(2)) {
    const auto& test = splits[static_cast<std::size_t>(m2 - summaries.data())].test;
    plots_ok &= write_cce_plot(out_path("fig-3.2-cce-labels-d1"), "Fig. 3.2: 3-sigma CCE of the D1 test labels", test, {}, "", vehicle);
    plots_ok &= write_cce_plot(out_path("fig-3.8-cce-dnn-d1"), "Fig. 3.8: vanilla DNN (model 2), seed 1", test,
                               m2->seeds.front().test_predictions, "DNN", vehicle);
  }
  if (const auto* m4 = summary_of(4)) {
    const auto& test = splits[static_cast<std::size_t>(m4 - summaries.data())].test;
    plots_ok &= write_cce_plot(out_path("fig-3.8-cce-pinn-d1"), "Fig. 3.8: PINN (model 4), seed 1", test,
                               m4->seeds.front().test_predictions, "PINN", vehicle);
  }
  if (!plots_ok) std::fprintf(stderr, "trustfly: warning: a gnuplot plot failed (scripts kept in %s)\n", o.out.c_str());

  // Training time per epoch, DNN (model 2) vs PINN (model 4), as Sec. 3.4.4 compares.
  const auto* dnn = summary_of(2);
  const auto* pinn_model = summary_of(4);
  if (dnn && pinn_model) {
    std::ostringstream t;
    t << "training time per epoch (thread CPU time, 1 thread, " << dnn->train_rows << " training rows): DNN (model 2) "
      << dnn->seconds_per_epoch << " s, PINN (model 4) " << pinn_model->seconds_per_epoch << " s, ratio "
      << pinn_model->seconds_per_epoch / dnn->seconds_per_epoch << " (thesis: 234 s vs 373 s for 300 epochs, ratio 1.59)\n";
    std::printf("%s", t.str().c_str());
    std::ofstream(std::filesystem::path(o.out) / "epoch-times.txt") << t.str();
  }
  std::printf("wrote %s/{table-3.3.txt,table-3.3-seeds.csv,fig-3.*.png,d*.csv,d*.info.txt}\n", o.out.c_str());
  return 0;
}

}  // namespace

void register_reproduce(CLI::App& app, Action& action) {
  auto o = std::make_shared<ReproduceOptions>();
  auto* cmd = app.add_subcommand("reproduce", "reproduce a thesis result on trustfly's own data");
  cmd->add_option("what", o->what, "table-3.3")->required()->check(CLI::IsMember({"table-3.3"}));
  cmd->add_flag("--reduced", o->reduced, "CI form: 2 seeds x 20 epochs (flagged REDUCED)");
  cmd->add_option("--seeds", o->seeds, "seeds per model (default 5, reduced 2)");
  cmd->add_option("--first-seed", o->first_seed, "first seed")->capture_default_str();
  cmd->add_option("--epochs", o->epochs, "epochs T (default 300, reduced 20)");
  cmd->add_option("--models", o->models, "only these model ids of Table 3.2 (e.g. 1,2,4)")->delimiter(',');
  cmd->add_option("--flight-scale", o->flight_scale, "scale the data sets' flight durations (< 1: flagged)")
      ->check(CLI::Range(0.05, 1.0))
      ->capture_default_str();
  cmd->add_option("--datasets", o->datasets_dir, "directory of d1.yaml, d2.yaml, d3.yaml")->capture_default_str();
  cmd->add_option("--out", o->out, "output directory")->capture_default_str();
  cmd->add_option("--lr-schedule", o->lr_schedule, "Adam learning rate over the epochs: constant (thesis) | cosine")
      ->check(CLI::IsMember({"constant", "cosine"}))
      ->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "trainings in parallel (one thread each)")->capture_default_str();
  cmd->add_option("--time-budget-min", o->time_budget_min,
                  "start no training after this many minutes of wall time (0: none); the table then has the seeds "
                  "done (seed-major order: every model's seed 1 first) and is flagged PARTIAL")
      ->check(CLI::Range(0.0, 1e5))
      ->capture_default_str();
  cmd->add_option("--from-seeds", o->from_seeds,
                  "train nothing: print the table and findings of these table-3.3-seeds.csv files together "
                  "(comma-separated; a model's seeds may come from several runs on the same data)")
      ->delimiter(',');
  cmd->callback([&action, o] { action = [o] { return run_table_3_3(*o); }; });
}

}  // namespace tf::cli
