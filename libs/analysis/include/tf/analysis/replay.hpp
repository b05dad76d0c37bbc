#pragma once
// The reservoir side of the post-hoc analysis: the ESN's readout is the only trained
// part; its features are a deterministic function of the inputs. So the analysis rebuilds
// the reservoir from the scenario's ESN configuration and seed, proves it is the one that
// flew (the snapshots' reservoir_fingerprint), and replays the logged measured states
// through it (5.2a, 5.12b) to get each layer's states X^(l) (5.3) at every step.
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "tf/analysis/flight_log.hpp"
#include "tf/esn/deep_reservoir.hpp"

namespace tf::analysis {

class FingerprintMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws FingerprintMismatch (naming the source, the step and both fingerprints in hex)
/// unless every snapshot's fingerprint and feature count are the reservoir's; throws
/// std::runtime_error when the log holds no snapshot.
void check_fingerprint(const FlightLog& log, const esn::DeepReservoir& reservoir);

/// u[k] = [p_z, v, eta, w] (5.12b) of every measured state: 10 x N. Throws
/// std::runtime_error naming the step of a non-finite state.
Eigen::MatrixXd reservoir_inputs(const FlightLog& log);

/// Runs a copy of the reservoir from zero on the inputs (input_count x N): per layer an
/// N x N_r matrix whose row k is x^(l)[k].
std::vector<Eigen::MatrixXd> layer_states(const esn::DeepReservoir& reservoir, const Eigen::MatrixXd& inputs);

/// The readout history W_out[1..M] (5.14), one row per snapshot: the row-major flattening
/// (output_count * feature_count columns), oldest first.
struct ReadoutSeries {
  Eigen::MatrixXd rows;
  std::vector<std::uint64_t> step;
  std::vector<std::uint64_t> version;
  std::vector<double> sim_time_s;
};
ReadoutSeries readout_series(const FlightLog& log);

/// Fingerprint as 0x%016x.
std::string hex_fingerprint(std::uint64_t fingerprint);

}  // namespace tf::analysis
