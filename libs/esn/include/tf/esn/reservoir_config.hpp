#pragma once
// Configuration of the deep reservoir (thesis (5.2a), Table 5.1). Defaults are Table 5.1.
#include <cstdint>

#include <Eigen/Core>

#include "tf/esn/types.hpp"
#include "tf/params/fields.hpp"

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

/// controllers.esn.reservoir: {...} (input_offset and input_scale, vectors of
/// input_count, are checked by validate(), as are input_count and N_l N_r <= 100000).
inline constexpr params::Field<ReservoirConfig> kReservoirFields[] = {
    {"units_per_layer", "", &ReservoirConfig::units_per_layer, params::closed(1, 10000), "N_r, units per layer"},
    {"layer_count", "", &ReservoirConfig::layer_count, params::closed(1, 1000), "N_l, layers"},
    {"input_scaling", "", &ReservoirConfig::input_scaling, params::open_closed(0.0, 1e6), "W_in = scaling U[-1, 1]"},
    {"inter_layer_scaling", "", &ReservoirConfig::inter_layer_scaling, params::open_closed(0.0, 1e6),
     "W_il = scaling U[-1, 1], layers 2..N_l"},
    {"spectral_radius", "", &ReservoirConfig::spectral_radius, params::open_closed(0.0, 100.0),
     "rho(W_state) of each layer ((5.4) needs < 1)"},
    {"leak_rate", "", &ReservoirConfig::leak_rate, params::open_closed(0.0, 1.0),
     "a in (5.1a); 1 = no leaky integration (Table 5.1's alpha = 0)"},
    {"washout_steps", "", &ReservoirConfig::washout_steps, params::closed(0, 1e9),
     "N_w, updates after a reset not used for training"},
};

}  // namespace tf::esn
