#pragma once
// Test input for `trustfly analyze` until `trustfly sim --out` writes MCAP logs: flies a
// scenario with a learning controller in one process (the roles of tf::sim, as
// run_embedded does) and writes what the logger would record on the trustfly topics
// (state/measured, state/true, disturbance/wrench, actuator/command, learner/esn_weights)
// as CDR through tf::dds::encode into an MCAP file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tf/sim/scenario.hpp"

namespace tf::testing {

struct EsnFlightLog {
  std::uint64_t reservoir_fingerprint = 0;
  std::uint64_t snapshots = 0;
  std::uint64_t steps = 0;  ///< measured states written (control steps + 1)
  /// The compensator's reservoir features [x^(1); ...; x^(N_l); 1] after each step, as
  /// the controller computed them in flight (to check the replay against).
  std::vector<Eigen::VectorXd> features;
  /// Raw reservoir inputs u[k] (5.12b), 10 x steps, for independent ESP checks.
  Eigen::MatrixXd inputs;
  /// The published readouts, one row-major W_out per row (snapshots x 6 feature_count).
  Eigen::MatrixXd readout_rows;
};

EsnFlightLog write_esn_flight_log(const sim::ScenarioSpec& spec, std::uint64_t run_seed,
                                  const std::filesystem::path& mcap_file, const std::string& controller = "esn");

}  // namespace tf::testing
