#include "tf/tsne/tsne.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "tf/tsne/affinities.hpp"
#include "tf/tsne/gradient.hpp"
#include "tf/tsne/pca.hpp"

namespace tf::tsne {
namespace {

/// Uniform in (0, 1]: 53 random bits, never 0 (so the logarithm below is finite).
double unit_open_closed(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53; }

}  // namespace

Embedding initial_embedding(int point_count, std::uint64_t seed, double stddev) {
  std::mt19937_64 rng(seed);
  Embedding y(point_count, 2);
  for (int i = 0; i < point_count; ++i) {
    const double radius = std::sqrt(-2.0 * std::log(unit_open_closed(rng)));
    const double angle = 2.0 * std::numbers::pi * unit_open_closed(rng);
    y(i, 0) = stddev * radius * std::cos(angle);
    y(i, 1) = stddev * radius * std::sin(angle);
  }
  return y;
}

TsneResult run_tsne(const Eigen::MatrixXd& rows, const TsneParams& params) {
  const int n = static_cast<int>(rows.rows());
  params.validate_for(n);
  const PcaResult pca = pca_reduce(rows, params.max_input_dims);

  TsneResult result;
  result.method = params.resolved_method(n);
  result.input_dims = static_cast<int>(pca.reduced.cols());
  result.explained_variance_fraction = pca.explained_variance_fraction;

  const bool exact = result.method == Method::kExact;
  DenseAffinities dense;
  SparseAffinities sparse;
  if (exact) {
    dense = dense_affinities(pca.reduced, params);
    result.worst_entropy_error_nats = dense.calibration.worst_entropy_error_nats;
  } else {
    sparse = sparse_affinities(pca.reduced, params);
    result.worst_entropy_error_nats = sparse.calibration.worst_entropy_error_nats;
  }
  auto kl = [&](const Embedding& y) { return exact ? kl_divergence(dense.p, y) : kl_divergence(sparse, y); };

  Embedding y = initial_embedding(n, params.seed, params.initial_stddev);
  Embedding update = Embedding::Zero(n, 2);
  Embedding gains = Embedding::Ones(n, 2);
  Embedding grad(n, 2);
  for (int it = 0; it < params.iterations; ++it) {
    const double exaggeration = it < params.exaggeration_iterations ? params.early_exaggeration : 1.0;
    const double momentum = it < params.momentum_switch_iteration ? params.initial_momentum : params.final_momentum;
    if (exact) {
      exact_gradient(dense.p, y, exaggeration, grad);
    } else {
      barnes_hut_gradient(sparse, y, params.theta, exaggeration, grad);
    }
    for (Eigen::Index i = 0; i < y.rows(); ++i) {
      for (Eigen::Index c = 0; c < 2; ++c) {
        double& gain = gains(i, c);
        gain = ((grad(i, c) > 0.0) != (update(i, c) > 0.0)) ? gain + 0.2 : gain * 0.8;
        if (gain < params.min_gain) gain = params.min_gain;
        update(i, c) = momentum * update(i, c) - params.learning_rate * gain * grad(i, c);
        y(i, c) += update(i, c);
      }
    }
    const Eigen::RowVector2d mean = y.colwise().mean();
    y.rowwise() -= mean;
    const int done = it + 1;
    if (params.kl_every > 0 && done % params.kl_every == 0) result.kl_history.push_back({done, kl(y)});
  }
  if (result.kl_history.empty() || result.kl_history.back().iteration != params.iterations) {
    result.kl_history.push_back({params.iterations, kl(y)});
  }
  result.final_kl = result.kl_history.back().kl;
  result.embedding = std::move(y);
  return result;
}

}  // namespace tf::tsne
