#include "tf/tsne/affinities.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "blobs.hpp"

namespace tf::tsne {
namespace {

/// Shannon entropy in nats, recomputed from the row (independent of the bisection's
/// shifted formula).
double entropy_of(const std::vector<double>& p) {
  double h = 0.0;
  for (const double v : p) {
    if (v > 0.0) h -= v * std::log(v);
  }
  return h;
}

TEST(Calibration, RowHitsTheTargetPerplexityAtAnyScale) {
  std::mt19937_64 rng(7);
  for (const double scale : {1e-6, 1.0, 1e6}) {
    for (const double perplexity : {5.0, 30.0, 80.0}) {
      std::vector<double> d2(200);
      for (double& d : d2) d = scale * static_cast<double>(rng() >> 11) * 0x1.0p-53 * 50.0;
      std::vector<double> p(d2.size());
      const RowCalibration row = calibrate_row(d2, perplexity, 1e-8, 200, p);
      double sum = 0.0;
      for (const double v : p) sum += v;
      EXPECT_NEAR(sum, 1.0, 1e-12);
      EXPECT_NEAR(entropy_of(p), std::log(perplexity), 1e-7) << "scale " << scale << " perplexity " << perplexity;
      EXPECT_NEAR(std::exp(entropy_of(p)) / perplexity, 1.0, 1e-6);
      EXPECT_NEAR(row.entropy_nats, entropy_of(p), 1e-9);
      // Gaussian in the distance: p_j / p_k = exp(-beta (d2_j - d2_k)).
      EXPECT_NEAR(std::log(p[0] / p[1]), -row.beta * (d2[0] - d2[1]), 1e-6 * (1.0 + std::abs(row.beta * d2[0])));
    }
  }
}

TEST(Calibration, DenseAffinitiesAreASymmetricDistribution) {
  const auto blobs = testing::make_blobs(3, 40, 6, 8.0, 3);
  TsneParams params;
  params.perplexity = 20.0;
  const DenseAffinities a = dense_affinities(blobs.rows, params);
  EXPECT_LE(a.calibration.worst_entropy_error_nats, params.entropy_tolerance_nats);
  for (const double h : a.calibration.entropy_nats) EXPECT_NEAR(h, std::log(20.0), 1e-5);
  EXPECT_NEAR(a.p.sum(), 1.0, 1e-12);
  EXPECT_EQ(a.p.diagonal().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.p - a.p.transpose()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GE(a.p.minCoeff(), 0.0);
}

TEST(Calibration, SparseAffinitiesKeepTheNearestNeighboursOnly) {
  const auto blobs = testing::make_blobs(3, 50, 5, 8.0, 4);
  TsneParams params;
  params.perplexity = 10.0;  // 30 neighbours per point
  const SparseAffinities s = sparse_affinities(blobs.rows, params);
  ASSERT_EQ(s.row_start.size(), 151u);
  double sum = 0.0;
  for (const double v : s.value) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_LE(s.calibration.worst_entropy_error_nats, params.entropy_tolerance_nats);
  const Eigen::MatrixXd d2 = squared_distances(blobs.rows);
  for (int i = 0; i < 150; ++i) {
    // Every stored neighbour of i is among its 30 nearest, or i is among the neighbour's.
    std::vector<double> row(d2.row(i).data(), d2.row(i).data() + 150);
    for (int e = s.row_start[static_cast<std::size_t>(i)]; e < s.row_start[static_cast<std::size_t>(i) + 1]; ++e) {
      const int j = s.column[static_cast<std::size_t>(e)];
      EXPECT_NE(i, j);
      if (e > s.row_start[static_cast<std::size_t>(i)]) {
        EXPECT_LT(s.column[static_cast<std::size_t>(e) - 1], j);
      }
      int closer_to_i = 0;
      int closer_to_j = 0;
      for (int k = 0; k < 150; ++k) {
        if (k != i && d2(i, k) < d2(i, j)) ++closer_to_i;
        if (k != j && d2(j, k) < d2(j, i)) ++closer_to_j;
      }
      EXPECT_TRUE(closer_to_i < 30 || closer_to_j < 30) << i << " -> " << j;
    }
  }
}

TEST(Calibration, PerplexityAboveThePointCountIsRefusedByName) {
  const auto blobs = testing::make_blobs(2, 5, 3, 5.0, 1);
  TsneParams params;
  params.perplexity = 30.0;
  try {
    (void)dense_affinities(blobs.rows, params);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tsne.perplexity"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("N - 1 = 9"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tf::tsne
