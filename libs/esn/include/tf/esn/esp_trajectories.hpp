#pragma once
// The state trajectories behind the ESP index (thesis Fig. 5.3): the reservoir run from
// the zero state and from N_ic random initial states, all driven by the same inputs.
// Uses exactly the initial states of esp_index() (same options, same random stream), so
// the index recomputed from `distance` equals esp_index(...).index_per_layer.
#include <vector>

#include <Eigen/Core>

#include "tf/esn/deep_reservoir.hpp"
#include "tf/esn/esp_index.hpp"

namespace tf::esn {

struct EspTrajectories {
  /// Per layer: N x (N_ic + 1), column 0 the run from zero, column j the run from the
  /// j-th random state: the state of unit `unit` of that layer after each input.
  std::vector<Eigen::MatrixXd> unit_state;
  /// Per layer: N x N_ic, |x_0^(l)[k] - x_j^(l)[k]|_2 over the whole layer (5.13's summand).
  std::vector<Eigen::MatrixXd> distance;
  /// (5.13) from `distance` (mean over k > N_w, then over j), and the spectral radii.
  EspReport report;
  int unit = 0;
};

/// inputs: input_count x N (raw, as for DeepReservoir::update), N > N_w; 0 <= unit < N_r.
/// Throws std::invalid_argument on bad sizes or options. Allocates (analysis only).
EspTrajectories esp_trajectories(const DeepReservoir& reservoir, const Eigen::MatrixXd& inputs,
                                 const EspOptions& options = {}, int unit = 0);

}  // namespace tf::esn
