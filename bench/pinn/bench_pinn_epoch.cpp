// Training time per epoch, vanilla DNN vs PINN (thesis Sec. 3.4.4: 234 s vs 373 s for 300
// epochs on an RTX 3060, ratio 1.59), measured in one command on the same D1 training
// split (60 % of the flight, ~9k rows), CPU, one thread. The DNN is the baseline; the
// ratio is PINN / DNN. Prints median and p99 per epoch of each, and 300-epoch totals.
// The figure of merit is the training thread's CPU time (the 2 cores are shared, so wall
// time measures the neighbours); the wall median is printed beside it. The four models
// are trained in interleaved rounds (DNN, PINN, DNN+BN, PINN+BN, DNN, ...), so a change
// of the neighbours' load during the command hits every model alike.
//   bench_pinn_epoch [DATASET.yaml] [EPOCHS] [ROUNDS]
//   (default configs/datasets/d1.yaml, 10 epochs per model, in 5 rounds of 2)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>
#include <vector>

#include "tf/dataset/dataset_spec.hpp"
#include "tf/pinn/table_3_3.hpp"
#include "tf/pinn/trainer.hpp"

namespace {

struct Stats {
  double median_s = 0.0;
  double p99_s = 0.0;
};

Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  Stats s;
  s.median_s = v[v.size() / 2];
  s.p99_s = v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(v.size())))];
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string spec_path = argc > 1 ? argv[1] : "configs/datasets/d1.yaml";
  const int epochs = argc > 2 ? std::atoi(argv[2]) : 10;
  const int rounds = argc > 3 ? std::atoi(argv[3]) : 5;
  if (epochs < 1 || rounds < 1 || epochs % rounds != 0) {
    std::fprintf(stderr, "bench_pinn_epoch: EPOCHS and ROUNDS must be >= 1, EPOCHS a multiple of ROUNDS\n");
    return 2;
  }
  try {
    const auto generated = tf::dataset::generate_dataset(tf::dataset::load_dataset_spec(spec_path));
    const auto split = tf::pinn::chronological_split(generated.table, 0.6, 0.2);
    std::printf("bench_pinn_epoch: %s, %zu training rows, 10 x 25 network, batch 64, %d epochs each in %d interleaved "
                "rounds, CPU 1 thread\n",
                spec_path.c_str(), split.train.rows(), epochs, rounds);
    struct Case {
      const char* name;
      tf::pinn::ModelKind kind;
      bool bn;
    };
    const Case cases[] = {{"DNN (model 2)", tf::pinn::ModelKind::kDnn, false},
                          {"PINN (model 4)", tf::pinn::ModelKind::kPinn, false},
                          {"DNN+BN (model 5)", tf::pinn::ModelKind::kDnn, true},
                          {"PINN+BN (model 6)", tf::pinn::ModelKind::kPinn, true}};
    constexpr std::size_t kCases = std::size(cases);
    std::vector<std::vector<double>> cpu(kCases), wall(kCases);
    for (int round = 0; round < rounds; ++round)
      for (std::size_t i = 0; i < kCases; ++i) {
        tf::pinn::TrainOptions o;
        o.kind = cases[i].kind;
        o.network.batch_norm = cases[i].bn;
        o.epochs = static_cast<std::uint32_t>(epochs / rounds);
        o.seed = static_cast<std::uint64_t>(round + 1);
        o.lambda.epochs = 300;  // the thesis schedule; lambda's value does not change the cost
        const auto model = tf::pinn::train_model(split.train, o);
        for (const auto& e : model.log()) {
          cpu[i].push_back(e.cpu_seconds);
          wall[i].push_back(e.seconds);
        }
      }
    std::vector<Stats> results;
    for (std::size_t i = 0; i < kCases; ++i) {
      const auto& c = cases[i];
      results.push_back(stats(cpu[i]));
      const Stats w = stats(wall[i]);
      std::printf("  %-18s per epoch CPU median %.4f s  p99 %.4f s  (wall median %.4f s)  -> 300 epochs %.1f s CPU\n",
                  c.name, results.back().median_s, results.back().p99_s, w.median_s, 300.0 * results.back().median_s);
    }
    std::printf("  ratio PINN / DNN (median CPU): %.3f without BN, %.3f with BN (thesis, GPU: 373 / 234 = 1.594)\n",
                results[1].median_s / results[0].median_s, results[3].median_s / results[2].median_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_pinn_epoch: %s\n", e.what());
    return 1;
  }
  return 0;
}
