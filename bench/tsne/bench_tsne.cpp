// bench_tsne [--scenario FILE] [--duration S] [--runs N] [--exact-runs N]
//
// Flies the scenario's esn controller (default configs/scenarios/thesis-5.6.3.yaml for
// 50 s: 2500 readouts of 6 x 101 weights at Ts = 0.02 s), then times t-SNE (PCA to 50
// dims, perplexity calibration, 1000 iterations) on the readout history with Barnes-Hut
// (theta 0.5) and exact, and on each layer's states with Barnes-Hut. Prints medians,
// p99 (= max for a handful of runs) and the exact / Barnes-Hut ratio, all measured here.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <time.h>
#include <unistd.h>

#include "esn_flight_log.hpp"
#include "tf/analysis/replay.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/learning_controller.hpp"
#include "tf/tsne/tsne.hpp"

namespace {

struct Timing {
  double median_s = 0.0;
  double p99_s = 0.0;
  double cpu_median_s = 0.0;  ///< this thread's CPU time: what the shared cores do not inflate
  double kl = 0.0;
  int runs = 0;
};

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double position = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(position);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (position - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

Timing time_tsne(const Eigen::MatrixXd& rows, tf::tsne::Method method, int runs) {
  tf::tsne::TsneParams params;
  params.method = method;
  params.kl_every = 0;  // only the final KL: keep the O(N^2) KL out of the Barnes-Hut time
  std::vector<double> seconds;
  std::vector<double> cpu_seconds;
  Timing t;
  for (int r = 0; r < runs; ++r) {
    params.seed = static_cast<std::uint64_t>(r + 1);
    const double cpu_start = thread_cpu_s();
    const auto start = std::chrono::steady_clock::now();
    const tf::tsne::TsneResult result = tf::tsne::run_tsne(rows, params);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    cpu_seconds.push_back(thread_cpu_s() - cpu_start);
    t.kl = result.final_kl;
  }
  t.median_s = percentile(seconds, 0.5);
  t.p99_s = percentile(seconds, 0.99);
  t.cpu_median_s = percentile(cpu_seconds, 0.5);
  t.runs = runs;
  return t;
}

void print(const char* what, const Timing& t) {
  std::printf("  %-40s wall median %8.3f s  p99 %8.3f s  cpu median %8.3f s  (%d runs)  KL %.4f\n", what,
              t.median_s, t.p99_s, t.cpu_median_s, t.runs, t.kl);
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_file = "configs/scenarios/thesis-5.6.3.yaml";
  double duration_s = 50.0;
  int runs = 3;
  int exact_runs = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--scenario")) scenario_file = argv[i + 1];
    else if (!std::strcmp(argv[i], "--duration")) duration_s = std::stod(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--runs")) runs = std::stoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--exact-runs")) exact_runs = std::stoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: %s [--scenario FILE] [--duration S] [--runs N] [--exact-runs N]\n", argv[0]);
      return 2;
    }
  }
  tf::sim::ScenarioSpec spec = tf::scenario::load_scenario(scenario_file);
  spec.duration_s = duration_s;
  const auto file = std::filesystem::temp_directory_path() / ("bench_tsne_" + std::to_string(getpid()) + ".mcap");
  const tf::testing::EsnFlightLog flight = tf::testing::write_esn_flight_log(spec, spec.seed, file);
  std::filesystem::remove(file);
  const auto controller = spec.controllers.make_for_run("esn", tf::sim::ControllerContext{spec.seed, spec.control_period_s});
  const tf::esn::DeepReservoir reservoir(
      dynamic_cast<const tf::sim::LearningController&>(*controller).params().reservoir);
  const auto states = tf::analysis::layer_states(reservoir, flight.inputs);

  std::printf("%s, %.0f s at Ts = %g s: readout history %lld x %lld, layer states %lld x %d (x %zu layers)\n",
              scenario_file.c_str(), duration_s, spec.control_period_s,
              static_cast<long long>(flight.readout_rows.rows()), static_cast<long long>(flight.readout_rows.cols()),
              static_cast<long long>(flight.inputs.cols()), reservoir.units_per_layer(), states.size());
  std::printf("t-SNE: perplexity 30, 1000 iterations (250 exaggerated), PCA to 50 dims, single thread\n");
  const Timing bh = time_tsne(flight.readout_rows, tf::tsne::Method::kBarnesHut, runs);
  print("readout history, Barnes-Hut (theta 0.5)", bh);
  const Timing exact = time_tsne(flight.readout_rows, tf::tsne::Method::kExact, exact_runs);
  print("readout history, exact (baseline)", exact);
  std::printf("  ratio exact / Barnes-Hut (medians): wall %.2f, cpu %.2f\n", exact.median_s / bh.median_s,
              exact.cpu_median_s / bh.cpu_median_s);
  for (std::size_t l = 0; l < states.size(); ++l) {
    const std::string what = "layer " + std::to_string(l + 1) + " states, Barnes-Hut";
    print(what.c_str(), time_tsne(states[l], tf::tsne::Method::kBarnesHut, runs));
  }
  return 0;
}
