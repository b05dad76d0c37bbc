#include "tf/tsne/pca.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace tf::tsne {

PcaResult pca_reduce(const Eigen::MatrixXd& rows, int max_dims) {
  if (max_dims < 1) throw std::invalid_argument("pca max_dims: expected >= 1, got " + std::to_string(max_dims));
  if (rows.rows() < 1 || rows.cols() < 1) {
    throw std::invalid_argument("pca input: expected at least one row and one column, got " +
                                std::to_string(rows.rows()) + " x " + std::to_string(rows.cols()));
  }
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    for (Eigen::Index j = 0; j < rows.cols(); ++j) {
      if (!std::isfinite(rows(i, j))) {
        throw std::invalid_argument("pca input: expected finite values, got " + std::to_string(rows(i, j)) +
                                    " at row " + std::to_string(i) + ", column " + std::to_string(j));
      }
    }
  }
  PcaResult result;
  const Eigen::MatrixXd centred = rows.rowwise() - rows.colwise().mean();
  if (rows.cols() <= max_dims) {
    result.reduced = centred;
    return result;
  }
  const Eigen::MatrixXd covariance = centred.transpose() * centred;  // scale does not matter
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  if (solver.info() != Eigen::Success) throw std::runtime_error("pca: the eigen-decomposition did not converge");
  // Eigen sorts eigenvalues ascending: the leading axes are the last columns.
  const Eigen::Index d = rows.cols();
  Eigen::MatrixXd axes(d, max_dims);
  double kept = 0.0;
  for (int k = 0; k < max_dims; ++k) {
    Eigen::VectorXd axis = solver.eigenvectors().col(d - 1 - k);
    Eigen::Index largest = 0;
    axis.cwiseAbs().maxCoeff(&largest);
    if (axis(largest) < 0.0) axis = -axis;
    axes.col(k) = axis;
    kept += std::max(0.0, solver.eigenvalues()(d - 1 - k));
  }
  const double total = solver.eigenvalues().cwiseMax(0.0).sum();
  result.explained_variance_fraction = total > 0.0 ? kept / total : 1.0;
  result.reduced = centred * axes;
  result.projected = true;
  return result;
}

}  // namespace tf::tsne
