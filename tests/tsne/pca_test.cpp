#include "tf/tsne/pca.hpp"

#include <gtest/gtest.h>

#include "blobs.hpp"
#include "tf/tsne/affinities.hpp"

namespace tf::tsne {
namespace {

TEST(Pca, LowRankDataKeepsEveryDistance) {
  // 60 points on a random 3-D subspace of R^80, shifted: 3 axes carry all the variance.
  std::mt19937_64 rng(21);
  Eigen::MatrixXd latent(60, 3);
  Eigen::MatrixXd basis(3, 80);
  for (Eigen::Index i = 0; i < latent.size(); ++i) latent.data()[i] = testing::standard_normal(rng);
  for (Eigen::Index i = 0; i < basis.size(); ++i) basis.data()[i] = testing::standard_normal(rng);
  const Eigen::MatrixXd rows = (latent * basis).rowwise() + Eigen::RowVectorXd::Constant(80, 3.0);
  const PcaResult r = pca_reduce(rows, 5);
  ASSERT_TRUE(r.projected);
  ASSERT_EQ(r.reduced.cols(), 5);
  EXPECT_NEAR(r.explained_variance_fraction, 1.0, 1e-12);
  const Eigen::MatrixXd before = squared_distances(rows);
  const Eigen::MatrixXd after = squared_distances(r.reduced);
  EXPECT_LT((before - after).cwiseAbs().maxCoeff(), 1e-9 * before.maxCoeff());
  EXPECT_LT(r.reduced.col(3).cwiseAbs().maxCoeff(), 1e-9);  // beyond the rank: nothing
}

TEST(Pca, ExplainedVarianceOfAxisAlignedData) {
  // Independent columns with standard deviations 1..6: keeping 2 keeps (36 + 25) / 91 in
  // expectation; check against the sample variances directly.
  std::mt19937_64 rng(2);
  Eigen::MatrixXd rows(4000, 6);
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    for (Eigen::Index j = 0; j < 6; ++j) rows(i, j) = static_cast<double>(j + 1) * testing::standard_normal(rng);
  }
  const PcaResult r = pca_reduce(rows, 2);
  EXPECT_NEAR(r.explained_variance_fraction, 61.0 / 91.0, 0.02);
  // The leading axis is the last column, signed positive.
  const Eigen::MatrixXd centred = rows.rowwise() - rows.colwise().mean();
  const double correlation = r.reduced.col(0).dot(centred.col(5)) / (r.reduced.col(0).norm() * centred.col(5).norm());
  EXPECT_GT(correlation, 0.99);
}

TEST(Pca, FewColumnsAreOnlyCentred) {
  const auto blobs = testing::make_blobs(2, 10, 4, 3.0, 5);
  const PcaResult r = pca_reduce(blobs.rows, 50);
  EXPECT_FALSE(r.projected);
  EXPECT_LT((r.reduced - (blobs.rows.rowwise() - blobs.rows.colwise().mean())).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Pca, NonFiniteInputNamesTheCell) {
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(4, 3);
  rows(2, 1) = std::nan("");
  try {
    (void)pca_reduce(rows, 2);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 2, column 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tf::tsne
