#include "tf/tsne/gradient.hpp"

#include <gtest/gtest.h>

#include "blobs.hpp"
#include "tf/tsne/tsne.hpp"

namespace tf::tsne {
namespace {

struct Fixture {
  DenseAffinities p;
  Embedding y;
};

Fixture small_problem(int per_cluster) {
  const auto blobs = testing::make_blobs(3, per_cluster, 5, 6.0, 11);
  TsneParams params;
  params.perplexity = 8.0;
  Fixture f{dense_affinities(blobs.rows, params), initial_embedding(3 * per_cluster, 5, 1.0)};
  return f;
}

TEST(Gradient, ExactMatchesFiniteDifferencesOfTheKl) {
  const Fixture f = small_problem(10);
  Embedding grad;
  exact_gradient(f.p.p, f.y, 1.0, grad);
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < f.y.rows(); ++i) {
    for (Eigen::Index c = 0; c < 2; ++c) {
      Embedding plus = f.y;
      Embedding minus = f.y;
      plus(i, c) += h;
      minus(i, c) -= h;
      const double numeric = (kl_divergence(f.p.p, plus) - kl_divergence(f.p.p, minus)) / (2.0 * h);
      EXPECT_NEAR(grad(i, c), numeric, 1e-6 * (1.0 + std::abs(numeric))) << "point " << i << " axis " << c;
    }
  }
}

TEST(Gradient, ExaggerationScalesOnlyTheAttraction) {
  const Fixture f = small_problem(8);
  Embedding g1;
  Embedding g12;
  Embedding g0;
  exact_gradient(f.p.p, f.y, 1.0, g1);
  exact_gradient(f.p.p, f.y, 12.0, g12);
  exact_gradient(f.p.p, f.y, 0.0, g0);  // repulsion only
  // g(a) = a * attraction + repulsion, linear in a.
  EXPECT_LT((g12 - (12.0 * (g1 - g0) + g0)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Gradient, BarnesHutWithThetaZeroIsTheExactGradient) {
  const Fixture f = small_problem(20);
  const SparseAffinities sparse = to_sparse(f.p.p);
  Embedding exact;
  Embedding bh;
  for (const double exaggeration : {1.0, 12.0}) {
    exact_gradient(f.p.p, f.y, exaggeration, exact);
    barnes_hut_gradient(sparse, f.y, 0.0, exaggeration, bh);
    EXPECT_LT((exact - bh).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + exact.cwiseAbs().maxCoeff()));
  }
  EXPECT_NEAR(kl_divergence(sparse, f.y), kl_divergence(f.p.p, f.y), 1e-12);
}

TEST(Gradient, BarnesHutWithThetaHalfIsClose) {
  // A spread-out embedding (as after the first iterations) where far cells are summarised.
  const auto blobs = testing::make_blobs(4, 50, 6, 6.0, 12);
  TsneParams params;
  params.perplexity = 15.0;
  const DenseAffinities p = dense_affinities(blobs.rows, params);
  const Embedding y = initial_embedding(200, 9, 10.0);
  Embedding exact;
  Embedding bh;
  exact_gradient(p.p, y, 1.0, exact);
  barnes_hut_gradient(to_sparse(p.p), y, 0.5, 1.0, bh);
  const double relative = (exact - bh).norm() / exact.norm();
  EXPECT_LT(relative, 0.05);
  EXPECT_GT(relative, 0.0);  // it did approximate
}

TEST(Gradient, DuplicatePointsDoNotBreakTheTree) {
  Embedding y(5, 2);
  y << 0, 0, 0, 0, 1, 1, 1, 1, -2, 0.5;
  Eigen::MatrixXd p = Eigen::MatrixXd::Constant(5, 5, 1.0 / 20.0);
  p.diagonal().setZero();
  Embedding exact;
  Embedding bh;
  exact_gradient(p, y, 1.0, exact);
  barnes_hut_gradient(to_sparse(p), y, 0.0, 1.0, bh);
  EXPECT_LT((exact - bh).cwiseAbs().maxCoeff(), 1e-14);
}

}  // namespace
}  // namespace tf::tsne
