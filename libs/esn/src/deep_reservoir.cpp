#include "tf/esn/deep_reservoir.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "tf/esn/fingerprint.hpp"
#include "validation.hpp"

namespace tf::esn {
namespace {

/// U[-1, 1) from the top 53 bits of one mt19937_64 draw. Exactly reproducible on every
/// platform (the standard fixes mt19937_64's output; it does not fix the output of
/// std::uniform_real_distribution).
double uniform_pm1(std::mt19937_64& rng) {
  const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
  return 2.0 * unit - 1.0;
}

Eigen::MatrixXd draw_uniform(std::mt19937_64& rng, int rows, int cols, double scale) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index c = 0; c < m.cols(); ++c) {
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      m(r, c) = scale * uniform_pm1(rng);
    }
  }
  return m;
}

/// Draws U[-1, 1]^(n x n) and rescales it to spectral radius `target` (5.4).
Eigen::MatrixXd draw_recurrent(std::mt19937_64& rng, int units, double target) {
  Eigen::MatrixXd m = draw_uniform(rng, units, units, 1.0);
  const double rho = spectral_radius_of(m);
  // A U[-1, 1] draw has rho = 0 only with probability 0 (e.g. N_r = 1 and an exact
  // zero); refuse rather than divide by it.
  if (!(rho > 1e-300)) {
    throw std::invalid_argument("reservoir.seed: the recurrent draw has spectral radius 0; choose another seed");
  }
  m *= target / rho;
  return m;
}

}  // namespace

double spectral_radius_of(const Eigen::MatrixXd& matrix) {
  if (matrix.rows() != matrix.cols() || matrix.rows() == 0) {
    throw std::invalid_argument("spectral_radius_of: expected a non-empty square matrix");
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(matrix, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("spectral_radius_of: the eigenvalue iteration did not converge");
  }
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

DeepReservoir::DeepReservoir(const ReservoirConfig& config) : config_(config) {
  config_.validate();
  const int nr = config_.units_per_layer;
  const int nl = config_.layer_count;
  std::mt19937_64 rng(config_.seed);

  input_weights_ = draw_uniform(rng, nr, config_.input_count, config_.input_scaling);
  recurrent_weights_.reserve(static_cast<std::size_t>(nl));
  inter_layer_weights_.reserve(static_cast<std::size_t>(nl - 1));
  recurrent_weights_.push_back(draw_recurrent(rng, nr, config_.spectral_radius));
  for (int l = 1; l < nl; ++l) {
    inter_layer_weights_.push_back(draw_uniform(rng, nr, nr, config_.inter_layer_scaling));
    recurrent_weights_.push_back(draw_recurrent(rng, nr, config_.spectral_radius));
  }
  spectral_radii_.reserve(static_cast<std::size_t>(nl));
  for (const Eigen::MatrixXd& w : recurrent_weights_) {
    spectral_radii_.push_back(spectral_radius_of(w));
  }

  input_offset_ = config_.input_offset.size() == 0 ? Eigen::VectorXd::Zero(config_.input_count)
                                                   : config_.input_offset;
  input_scale_ = config_.input_scale.size() == 0 ? Eigen::VectorXd::Ones(config_.input_count)
                                                 : config_.input_scale;
  features_ = Eigen::VectorXd::Zero(config_.feature_count());
  features_(features_.size() - 1) = 1.0;  // readout bias
  normalised_input_ = Eigen::VectorXd::Zero(config_.input_count);
  preactivation_ = Eigen::VectorXd::Zero(nr);
  compute_fingerprint();
}

void DeepReservoir::compute_fingerprint() {
  Fnv1a64 h;
  h.add_bytes("trustfly.esn.deep_reservoir.v1");
  h.add_i64(config_.input_count);
  h.add_i64(config_.units_per_layer);
  h.add_i64(config_.layer_count);
  h.add_f64(config_.input_scaling);
  h.add_f64(config_.inter_layer_scaling);
  h.add_f64(config_.spectral_radius);
  h.add_f64(config_.leak_rate);
  h.add_i64(config_.washout_steps);
  h.add_u64(config_.seed);
  const auto add_matrix = [&h](const Eigen::MatrixXd& m) {
    h.add_i64(m.rows());
    h.add_i64(m.cols());
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      for (Eigen::Index r = 0; r < m.rows(); ++r) {
        h.add_f64(m(r, c));
      }
    }
  };
  add_matrix(input_offset_);
  add_matrix(input_scale_);
  add_matrix(input_weights_);
  for (int l = 0; l < config_.layer_count; ++l) {
    if (l > 0) {
      add_matrix(inter_layer_weights_[static_cast<std::size_t>(l - 1)]);
    }
    add_matrix(recurrent_weights_[static_cast<std::size_t>(l)]);
  }
  fingerprint_ = h.value();
}

void DeepReservoir::reset() {
  features_.head(features_.size() - 1).setZero();
  updates_since_reset_ = 0;
}

void DeepReservoir::set_layer_state(int layer, const Eigen::Ref<const Eigen::VectorXd>& state) {
  detail::require_int("DeepReservoir::set_layer_state layer", layer, 0, config_.layer_count - 1);
  if (state.size() != config_.units_per_layer) {
    detail::fail_range("DeepReservoir::set_layer_state state.size()",
                       "units_per_layer = " + std::to_string(config_.units_per_layer), state.size());
  }
  features_.segment(static_cast<Eigen::Index>(layer) * config_.units_per_layer, config_.units_per_layer) = state;
}

void DeepReservoir::update(const Eigen::Ref<const Eigen::VectorXd>& input) {
  if (input.size() != config_.input_count) {
    throw std::invalid_argument("DeepReservoir::update: input size differs from reservoir.input_count");
  }
  const Eigen::Index nr = config_.units_per_layer;
  const double a = config_.leak_rate;
  normalised_input_ = (input - input_offset_).cwiseProduct(input_scale_);
  for (int l = 0; l < config_.layer_count; ++l) {
    auto x = features_.segment(static_cast<Eigen::Index>(l) * nr, nr);
    // Drive term: the input for layer 1, the new state x^(l-1)[k] of the layer below
    // otherwise (5.2a).
    if (l == 0) {
      preactivation_.noalias() = input_weights_ * normalised_input_;
    } else {
      preactivation_.noalias() =
          inter_layer_weights_[static_cast<std::size_t>(l - 1)] * features_.segment((l - 1) * nr, nr);
    }
    preactivation_.noalias() += recurrent_weights_[static_cast<std::size_t>(l)] * x;
    if (a == 1.0) {
      x = preactivation_.array().tanh().matrix();  // (5.2a) exactly
    } else {
      x = (1.0 - a) * x + a * preactivation_.array().tanh().matrix();  // (5.1a)
    }
  }
  ++updates_since_reset_;
}

Eigen::VectorXd::ConstSegmentReturnType DeepReservoir::layer_state(int layer) const {
  detail::require_int("DeepReservoir::layer_state layer", layer, 0, config_.layer_count - 1);
  return features_.segment(static_cast<Eigen::Index>(layer) * config_.units_per_layer, config_.units_per_layer);
}

const Eigen::MatrixXd& DeepReservoir::inter_layer_weights(int layer) const {
  detail::require_int("DeepReservoir::inter_layer_weights layer", layer, 1, config_.layer_count - 1);
  return inter_layer_weights_[static_cast<std::size_t>(layer - 1)];
}

const Eigen::MatrixXd& DeepReservoir::recurrent_weights(int layer) const {
  detail::require_int("DeepReservoir::recurrent_weights layer", layer, 0, config_.layer_count - 1);
  return recurrent_weights_[static_cast<std::size_t>(layer)];
}

double DeepReservoir::spectral_radius(int layer) const {
  detail::require_int("DeepReservoir::spectral_radius layer", layer, 0, config_.layer_count - 1);
  return spectral_radii_[static_cast<std::size_t>(layer)];
}

}  // namespace tf::esn
