#pragma once
// The deep reservoir of thesis (5.2a): N_l tanh layers, layer 1 driven by the input,
// layer l > 1 by the new state of layer l - 1, each with its own recurrent matrix:
//
//   x^(1)[k] = (1 - a) x^(1)[k-1] + a tanh(W_in u_n[k]          + W^(1) x^(1)[k-1])
//   x^(l)[k] = (1 - a) x^(l)[k-1] + a tanh(W_il^(l) x^(l-1)[k]  + W^(l) x^(l)[k-1])
//
// with a = leak_rate (a = 1 is exactly (5.2a); see ReservoirConfig::leak_rate) and u_n
// the normalised input. The readout features are [x^(1); ...; x^(N_l); 1] (the states of
// all layers, as W_out in (5.14) stacks the per-layer readouts, plus a bias).
//
// Weights are drawn once at construction from std::mt19937_64(seed), uniform on
// [-1, 1] through our own 53-bit mapping (std::uniform_real_distribution is
// implementation-defined), in this order: W_in, W^(1), then W_il^(l), W^(l) for
// l = 2..N_l, each column-major. Each W^(l) is rescaled to the configured spectral
// radius with the eigenvalues from Eigen::EigenSolver.
//
// update() allocates nothing; the object is copyable (the ESP index runs copies).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tf/esn/reservoir_config.hpp"

namespace tf::esn {

class DeepReservoir {
 public:
  /// Validates the configuration (std::invalid_argument) and draws the weights.
  explicit DeepReservoir(const ReservoirConfig& config);

  const ReservoirConfig& config() const { return config_; }
  int input_count() const { return config_.input_count; }
  int layer_count() const { return config_.layer_count; }
  int units_per_layer() const { return config_.units_per_layer; }
  /// N_l N_r + 1.
  int feature_count() const { return config_.feature_count(); }

  /// All layer states to zero (the thesis initialises the reservoir from zeros).
  void reset();
  /// Sets the state of one layer (ESP index, tests). Size units_per_layer.
  void set_layer_state(int layer, const Eigen::Ref<const Eigen::VectorXd>& state);
  /// One step of (5.2a) with the raw (not yet normalised) input, size input_count.
  void update(const Eigen::Ref<const Eigen::VectorXd>& input);

  /// [x^(1); ...; x^(N_l); 1] after the latest update.
  const Eigen::VectorXd& features() const { return features_; }
  Eigen::VectorXd::ConstSegmentReturnType layer_state(int layer) const;
  /// Updates since construction or the last reset().
  std::uint64_t updates_since_reset() const { return updates_since_reset_; }
  /// True once more than washout_steps updates happened since the reset, i.e. the
  /// current features may be used for training.
  bool washed_out() const {
    return updates_since_reset_ > static_cast<std::uint64_t>(config_.washout_steps);
  }

  /// W_in, N_r x N_u (input scaling included).
  const Eigen::MatrixXd& input_weights() const { return input_weights_; }
  /// W_il^(l), N_r x N_r, for layer = 1..N_l-1 (0-based: the input of layer `layer`).
  const Eigen::MatrixXd& inter_layer_weights(int layer) const;
  /// W^(l), N_r x N_r, 0-based layer.
  const Eigen::MatrixXd& recurrent_weights(int layer) const;
  /// rho(W^(l)) recomputed from the rescaled matrix at construction.
  double spectral_radius(int layer) const;
  /// 64-bit FNV-1a of (format tag, configuration, seed, normalisation, every weight's
  /// bits). Equal fingerprints mean bitwise-identical feature maps.
  std::uint64_t fingerprint() const { return fingerprint_; }

 private:
  void compute_fingerprint();

  ReservoirConfig config_;
  Eigen::MatrixXd input_weights_;
  std::vector<Eigen::MatrixXd> inter_layer_weights_;  // index l-1 for layer l >= 1
  std::vector<Eigen::MatrixXd> recurrent_weights_;
  std::vector<double> spectral_radii_;
  Eigen::VectorXd input_offset_;  // resolved (zeros / ones when the config left them empty)
  Eigen::VectorXd input_scale_;
  Eigen::VectorXd features_;
  Eigen::VectorXd normalised_input_;  // scratch, N_u
  Eigen::VectorXd preactivation_;     // scratch, N_r
  std::uint64_t updates_since_reset_ = 0;
  std::uint64_t fingerprint_ = 0;
};

/// rho(M): the largest |eigenvalue| of a square matrix (Eigen::EigenSolver; allocates).
double spectral_radius_of(const Eigen::MatrixXd& matrix);

}  // namespace tf::esn
