#pragma once
// Configuration of the deep reservoir (thesis (5.2a), Table 5.1). Defaults are Table 5.1.
#include <cstdint>

#include <Eigen/Core>

#include "tf/esn/types.hpp"

namespace tf::esn {

struct ReservoirConfig {
  /// N_u, network inputs (10 for the quadrotor encoding u = [p_z, v, eta, w]).
  int input_count = kQuadrotorInputCount;
  /// N_r, reservoir units per layer.
  int units_per_layer = 20;
  /// N_l, reservoir layers. The readout sees all layers: feature_count = N_l N_r + 1.
  int layer_count = 5;
  /// W_in = input_scaling * U[-1, 1]^(N_r x N_u).
  double input_scaling = 1.0;
  /// W_il^(l) = inter_layer_scaling * U[-1, 1]^(N_r x N_r), l = 2..N_l.
  double inter_layer_scaling = 1.0;
  /// rho(W_state^(l)) after rescaling a U[-1, 1] draw (thesis: 0.9; (5.4) needs < 1 for
  /// the echo state property; larger values are accepted for ESP experiments).
  double spectral_radius = 0.9;
  /// Leaking rate a in x_new = (1 - a) x_old + a tanh(...), (5.1a). a = 1 is (5.2a), the
  /// deep ESN without leaky integration; Table 5.1's "alpha = 0" is read as "no leaky
  /// integration", i.e. a = 1 here (a = 0 would freeze the state, so it is rejected).
  double leak_rate = 1.0;
  /// N_w: reservoir states of the first N_w updates after a reset are not used for
  /// training (they still depend on the zero initial state).
  int washout_steps = 5;
  /// Seed of the std::mt19937_64 stream that draws every weight.
  std::uint64_t seed = 1;
  /// Optional input normalisation u_n = (u - input_offset) .* input_scale, applied before
  /// W_in. Empty vectors mean offset 0 and scale 1; otherwise size input_count.
  Eigen::VectorXd input_offset;
  Eigen::VectorXd input_scale;

  int feature_count() const { return layer_count * units_per_layer + 1; }

  /// Throws std::invalid_argument("<field>: expected <range>, got <value>").
  void validate() const;
};

}  // namespace tf::esn
