// fnn_record_run SCENARIO CONTROLLER SEED OUT.mcap: flies one embedded run and writes it
// as the logger records it. A stand-in used by scripts/table-5.2b until `trustfly sim
// --out` writes run.mcap itself.
#include <cstdio>
#include <exception>
#include <string>

#include "run_mcap.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/embedded_run.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s SCENARIO CONTROLLER SEED OUT.mcap\n", argv[0]);
    return 2;
  }
  try {
    const auto spec = tf::scenario::load_scenario(argv[1]);
    const auto run = tf::sim::run_embedded(spec, argv[2], std::stoull(argv[3]));
    tf::fnn::testing::write_run_mcap(argv[4], run.rows, spec.vehicle_id);
    std::printf("%s: %zu steps of %s, seed %s, MAE [%.4f, %.4f, %.4f] m\n", argv[4], run.rows.size(), argv[2],
                argv[3], run.metrics.mae_m[0], run.metrics.mae_m[1], run.metrics.mae_m[2]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fnn_record_run: error: %s\n", e.what());
    return 1;
  }
}
