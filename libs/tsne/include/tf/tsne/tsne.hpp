#pragma once
// One t-SNE run (van der Maaten & Hinton 2008, Algorithm 1, with the tricks of its
// Sec. 3.4; Barnes-Hut per van der Maaten 2014):
//
//   1. PCA to at most max_input_dims columns (pca.hpp)
//   2. P: per-point perplexity calibration, symmetrised (affinities.hpp)
//   3. Y(0) ~ N(0, initial_stddev^2 I) from std::mt19937_64(seed) through our own
//      53-bit uniform + Box-Muller (std::normal_distribution is implementation-defined)
//   4. for t = 1..T: g = dC/dY with P x early_exaggeration while t <= exaggeration_iterations
//        gains = sign(g) != sign(dY) ? gains + 0.2 : 0.8 gains, >= min_gain
//        dY = momentum(t) dY - learning_rate gains .* g;  Y += dY;  Y -= mean(Y)
//
// Single-threaded with a fixed summation order: the same input and seed give the same
// embedding bit for bit.
#include <vector>

#include <Eigen/Core>

#include "tf/tsne/params.hpp"
#include "tf/tsne/quadtree.hpp"

namespace tf::tsne {

struct KlCheckpoint {
  int iteration = 0;  ///< iterations done when it was measured
  double kl = 0.0;    ///< KL(P || Q) with the un-exaggerated P
};

struct TsneResult {
  Embedding embedding;  ///< N x 2, centred
  Method method = Method::kExact;
  int input_dims = 0;       ///< columns after PCA
  double explained_variance_fraction = 1.0;
  double worst_entropy_error_nats = 0.0;  ///< perplexity calibration
  std::vector<KlCheckpoint> kl_history;
  double final_kl = 0.0;
};

/// rows: N x D, one point per row, finite. Throws std::invalid_argument on bad parameters
/// (naming the field) or input.
TsneResult run_tsne(const Eigen::MatrixXd& rows, const TsneParams& params);

/// Step 3 alone: the seeded initial embedding.
Embedding initial_embedding(int point_count, std::uint64_t seed, double stddev);

}  // namespace tf::tsne
