// write_esn_flight_log SCENARIO OUT.mcap [RUN_SEED] [DURATION_S]: an MCAP log of an esn
// flight, as the logger would record it, for `trustfly analyze` and bench/tsne.
#include <cstdio>
#include <exception>
#include <string>

#include "esn_flight_log.hpp"
#include "tf/scenario/scenario_loader.hpp"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 5) {
    std::fprintf(stderr, "usage: %s SCENARIO OUT.mcap [RUN_SEED] [DURATION_S]\n", argv[0]);
    return 2;
  }
  try {
    tf::sim::ScenarioSpec spec = tf::scenario::load_scenario(argv[1]);
    const std::uint64_t seed = argc > 3 ? std::stoull(argv[3]) : spec.seed;
    if (argc > 4) spec.duration_s = std::stod(argv[4]);
    const auto log = tf::testing::write_esn_flight_log(spec, seed, argv[2]);
    std::printf("%s: %llu states, %llu weight snapshots, reservoir fingerprint 0x%016llx (run seed %llu)\n", argv[2],
                static_cast<unsigned long long>(log.steps), static_cast<unsigned long long>(log.snapshots),
                static_cast<unsigned long long>(log.reservoir_fingerprint), static_cast<unsigned long long>(seed));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_esn_flight_log: error: %s\n", e.what());
    return 1;
  }
}
