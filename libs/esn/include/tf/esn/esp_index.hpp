#pragma once
// Post-hoc check of the reservoir dynamics (thesis 5.5): the echo state property index
//
//   ESPI^(l) = 1/N_ic sum_j [ 1/(N - N_w) sum_{k = N_w+1..N} |x_0^(l)[k] - x_j^(l)[k]|_2 ]   (5.13)
//
// where x_0 is the reservoir run from the zero state and x_j from a random initial
// state (every layer uniform in [-amplitude, amplitude]^N_r), all driven by the same
// input sequence. A reservoir with the ESP forgets its initial state, so ESPI -> 0
// as the run grows; the spectral radii (5.4) are reported alongside.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tf/esn/deep_reservoir.hpp"

namespace tf::esn {

struct EspOptions {
  /// N_ic >= 1.
  int initial_conditions = 10;
  /// Seed of the std::mt19937_64 stream for the initial states.
  std::uint64_t seed = 1;
  /// Initial states are uniform in [-amplitude, amplitude] (tanh range: 1).
  double initial_state_amplitude = 1.0;
  /// N_w; -1 takes the reservoir's washout_steps.
  int washout_steps = -1;

  void validate() const;
};

struct EspReport {
  /// ESPI^(l), l = 1..N_l (index 0 = first layer).
  std::vector<double> index_per_layer;
  /// rho(W^(l)).
  std::vector<double> spectral_radius_per_layer;
  int initial_conditions = 0;
  int washout_steps = 0;
  /// N, the number of input samples.
  int steps = 0;
};

/// Runs copies of `reservoir` (its current state is not used or changed) on `inputs`
/// (input_count x N, raw inputs as given to DeepReservoir::update; N > N_w).
/// Throws std::invalid_argument on bad sizes or options. Allocates (analysis only).
EspReport esp_index(const DeepReservoir& reservoir, const Eigen::MatrixXd& inputs, const EspOptions& options = {});

}  // namespace tf::esn
