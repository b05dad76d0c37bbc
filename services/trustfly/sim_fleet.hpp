#pragma once
// `trustfly sim --fleet MANIFEST` (sim_fleet.cpp).
#include <optional>
#include <string>

namespace tf::cli {

struct FleetSimOptions {
  std::string manifest;
  std::optional<double> duration_s;
  std::string out_dir;  ///< the vehicles' scenario files and the summary; empty: none kept
  bool json = false;
  unsigned jobs = 1;
};

/// Prints each vehicle's summary and the fleet metrics; 3 if a vehicle diverged.
int run_fleet_sim(const FleetSimOptions& options);

}  // namespace tf::cli
