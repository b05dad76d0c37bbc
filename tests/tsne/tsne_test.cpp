#include "tf/tsne/tsne.hpp"

#include <cstring>

#include <gtest/gtest.h>

#include "blobs.hpp"
#include "tf/tsne/affinities.hpp"
#include "tf/tsne/gradient.hpp"

namespace tf::tsne {
namespace {

/// Leave-one-out 1-nearest-neighbour label agreement in the embedding.
double nearest_neighbour_agreement(const Embedding& y, const std::vector<int>& label) {
  int agree = 0;
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    Eigen::Index nearest = -1;
    for (Eigen::Index j = 0; j < y.rows(); ++j) {
      const double d = (y.row(i) - y.row(j)).squaredNorm();
      if (j != i && d < best) {
        best = d;
        nearest = j;
      }
    }
    agree += label[static_cast<std::size_t>(i)] == label[static_cast<std::size_t>(nearest)] ? 1 : 0;
  }
  return static_cast<double>(agree) / static_cast<double>(y.rows());
}

/// Mean silhouette (Rousseeuw 1987) of the labelled embedding: 1 = tight, far clusters.
double silhouette(const Embedding& y, const std::vector<int>& label, int clusters) {
  double total = 0.0;
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    std::vector<double> sum(static_cast<std::size_t>(clusters), 0.0);
    std::vector<int> count(static_cast<std::size_t>(clusters), 0);
    for (Eigen::Index j = 0; j < y.rows(); ++j) {
      if (j == i) continue;
      sum[static_cast<std::size_t>(label[static_cast<std::size_t>(j)])] += (y.row(i) - y.row(j)).norm();
      ++count[static_cast<std::size_t>(label[static_cast<std::size_t>(j)])];
    }
    const int own = label[static_cast<std::size_t>(i)];
    const double a = sum[static_cast<std::size_t>(own)] / count[static_cast<std::size_t>(own)];
    double b = std::numeric_limits<double>::infinity();
    for (int c = 0; c < clusters; ++c) {
      if (c != own) b = std::min(b, sum[static_cast<std::size_t>(c)] / count[static_cast<std::size_t>(c)]);
    }
    total += (b - a) / std::max(a, b);
  }
  return total / static_cast<double>(y.rows());
}

class Separation : public ::testing::TestWithParam<Method> {};

TEST_P(Separation, GaussianBlobsComeOutSeparated) {
  // 4 blobs in 20-D (PCA keeps 20 < 50), centres sqrt(2) * 8 = 11.3 sigma apart.
  const auto blobs = testing::make_blobs(4, 75, 20, 8.0, 31);
  TsneParams params;
  params.method = GetParam();
  params.seed = 4;
  const TsneResult r = run_tsne(blobs.rows, params);
  EXPECT_EQ(r.method, GetParam());
  EXPECT_EQ(r.embedding.rows(), 300);
  EXPECT_GE(nearest_neighbour_agreement(r.embedding, blobs.label), 0.99);
  EXPECT_GT(silhouette(r.embedding, blobs.label, 4), 0.6);
  // Control: the same metric on the initial embedding (no structure) is near chance.
  const Embedding start = initial_embedding(300, params.seed, params.initial_stddev);
  EXPECT_LT(silhouette(start, blobs.label, 4), 0.1);
}

INSTANTIATE_TEST_SUITE_P(BothMethods, Separation, ::testing::Values(Method::kExact, Method::kBarnesHut));

TEST(Tsne, HighDimensionalInputGoesThroughPca) {
  const auto blobs = testing::make_blobs(3, 40, 120, 10.0, 8);
  TsneParams params;
  const TsneResult r = run_tsne(blobs.rows, params);
  EXPECT_EQ(r.input_dims, 50);
  EXPECT_GE(nearest_neighbour_agreement(r.embedding, blobs.label), 0.99);
  EXPECT_GT(silhouette(r.embedding, blobs.label, 3), 0.6);
}

TEST(Tsne, SameSeedSameEmbeddingBitForBit) {
  const auto blobs = testing::make_blobs(3, 40, 8, 5.0, 2);
  for (const Method method : {Method::kExact, Method::kBarnesHut}) {
    TsneParams params;
    params.method = method;
    params.iterations = 400;
    params.seed = 77;
    const TsneResult a = run_tsne(blobs.rows, params);
    const TsneResult b = run_tsne(blobs.rows, params);
    ASSERT_EQ(a.embedding.size(), b.embedding.size());
    EXPECT_EQ(std::memcmp(a.embedding.data(), b.embedding.data(), sizeof(double) * a.embedding.size()), 0);
    EXPECT_EQ(a.final_kl, b.final_kl);
    params.seed = 78;
    const TsneResult c = run_tsne(blobs.rows, params);
    EXPECT_GT((a.embedding - c.embedding).cwiseAbs().maxCoeff(), 1e-3) << to_string(method);
  }
}

TEST(Tsne, KlDecreasesAfterTheExaggeration) {
  const auto blobs = testing::make_blobs(5, 40, 10, 4.0, 9);
  for (const Method method : {Method::kExact, Method::kBarnesHut}) {
    TsneParams params;
    params.method = method;
    params.kl_every = 25;
    const TsneResult r = run_tsne(blobs.rows, params);
    const DenseAffinities p = dense_affinities(blobs.rows, params);
    const double kl_start = kl_divergence(p.p, initial_embedding(200, params.seed, params.initial_stddev));
    double previous = std::numeric_limits<double>::infinity();
    double at_300 = 0.0;
    for (const KlCheckpoint& c : r.kl_history) {
      if (c.iteration == 300) at_300 = c.kl;
      if (c.iteration < 300) continue;  // the exaggeration phase optimises a different cost
      EXPECT_LE(c.kl, previous * (1.0 + 1e-3)) << to_string(method) << " iteration " << c.iteration;
      previous = c.kl;
    }
    EXPECT_LT(r.final_kl, at_300);
    // The Barnes-Hut P is sparse, so compare each method's KL with its own start.
    const double own_start = method == Method::kExact ? kl_start : kl_divergence(sparse_affinities(blobs.rows, params),
                                                                                  initial_embedding(200, params.seed, params.initial_stddev));
    EXPECT_LT(r.final_kl, 0.5 * own_start) << to_string(method);
  }
}

TEST(Tsne, AutoPicksBarnesHutAboveTheThreshold) {
  TsneParams params;
  params.exact_max_points = 100;
  EXPECT_EQ(params.resolved_method(100), Method::kExact);
  EXPECT_EQ(params.resolved_method(101), Method::kBarnesHut);
  EXPECT_EQ(params.neighbour_count(1000), 90);
  EXPECT_EQ(params.neighbour_count(50), 49);
}

TEST(Tsne, BadParametersNameTheField) {
  TsneParams params;
  params.theta = -1.0;
  EXPECT_THROW(params.validate(), std::invalid_argument);
  try {
    params.validate();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tsne.theta"), std::string::npos);
  }
}

}  // namespace
}  // namespace tf::tsne
