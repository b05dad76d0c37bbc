#pragma once
// PCA pre-reduction before t-SNE (van der Maaten & Hinton 2008, Sec. 4.2, reduce to 30-50
// dimensions first): distances in the leading principal subspace keep most of the
// structure and make the O(N^2 D) neighbour search affordable.
#include <Eigen/Core>

namespace tf::tsne {

struct PcaResult {
  /// N x k: the centred rows projected on the k leading principal axes (k = D when
  /// D <= max_dims: then just the centred rows, no rotation).
  Eigen::MatrixXd reduced;
  /// Variance kept / total variance (1 when nothing was dropped; 1 for constant data).
  double explained_variance_fraction = 1.0;
  bool projected = false;
};

/// rows: N x D, one point per row (finite; std::invalid_argument otherwise, naming the
/// row and column). Eigenvectors of the covariance from Eigen::SelfAdjointEigenSolver,
/// each signed so that its largest-magnitude entry is positive (a unique result).
PcaResult pca_reduce(const Eigen::MatrixXd& rows, int max_dims);

}  // namespace tf::tsne
