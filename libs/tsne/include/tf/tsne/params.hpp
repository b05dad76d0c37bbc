#pragma once
// Parameters of one t-SNE run. Defaults are those of van der Maaten & Hinton (2008) and of
// the reference bhtsne implementation: perplexity 30, 1000 iterations, learning rate 200,
// early exaggeration 12 for the first 250 iterations, momentum 0.5 then 0.8 from
// iteration 250, adaptive gains (+0.2 / x0.8, floor 0.01), Barnes-Hut theta 0.5.
#include <cstdint>

namespace tf::tsne {

enum class Method {
  kAuto,       ///< exact up to exact_max_points points, Barnes-Hut above
  kExact,      ///< dense P and the O(N^2) gradient
  kBarnesHut,  ///< sparse P over the 3 * perplexity nearest neighbours, quadtree gradient
};

const char* to_string(Method method);

struct TsneParams {
  /// Target perplexity 2^H of every conditional P_{.|i} (effective neighbour count);
  /// needs 1 <= perplexity < N - 1 (checked by validate_for()).
  double perplexity = 30.0;
  /// Gradient-descent iterations in all.
  int iterations = 1000;
  /// P is multiplied by early_exaggeration for the first exaggeration_iterations.
  int exaggeration_iterations = 250;
  double early_exaggeration = 12.0;
  /// Step size eta of the update Y += momentum * dY - eta * gains .* grad.
  double learning_rate = 200.0;
  double initial_momentum = 0.5;
  double final_momentum = 0.8;
  /// Iteration at which the momentum switches from initial to final.
  int momentum_switch_iteration = 250;
  /// Lower bound of the per-coordinate adaptive gains (Jacobs 1988, as in tsne.m).
  double min_gain = 0.01;

  Method method = Method::kAuto;
  /// kAuto: exact for N <= exact_max_points.
  int exact_max_points = 1000;
  /// Barnes-Hut opening criterion: a cell of side s at distance d is one body if s/d < theta.
  double theta = 0.5;

  /// Inputs with more columns are first projected on their leading principal components.
  int max_input_dims = 50;
  /// Seed of the std::mt19937_64 stream of the initial embedding.
  std::uint64_t seed = 1;
  /// The initial embedding is N(0, initial_stddev^2) per coordinate.
  double initial_stddev = 1e-4;
  /// KL(P||Q) is recorded every kl_every iterations (and after the last one); 0: last only.
  int kl_every = 50;

  /// Bisection on the precision beta_i stops when |H_i - ln(perplexity)| <= this (nats).
  double entropy_tolerance_nats = 1e-5;
  int max_bisection_steps = 200;

  /// Throws std::invalid_argument("<field>: expected <range>, got <value>").
  void validate() const;
  /// validate() plus the checks that depend on the number of points.
  void validate_for(int point_count) const;
  /// The method a run on point_count points uses.
  Method resolved_method(int point_count) const;
  /// Nearest neighbours per point for Barnes-Hut: min(N - 1, floor(3 perplexity)).
  int neighbour_count(int point_count) const;
};

}  // namespace tf::tsne
