#pragma once
// Independent reference for the readout: the weighted ridge problem
//   min_W sum_i w_i |W x_i - y_i|^2 + lambda |W|_F^2
// written as one stacked least-squares problem [sqrt(w_i) x_i^T; sqrt(lambda) I] W^T =
// [sqrt(w_i) y_i^T; 0] and solved by Householder QR: neither the normal equations of the
// primal form nor the Gram matrix of the dual form appear.
#include <Eigen/Core>
#include <Eigen/QR>

#include "tf/esn/types.hpp"

namespace tf::esn::test {

/// X: F x n (columns = samples), Y: N_y x n, weights: n.
inline ReadoutMatrix ridge_by_qr(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, const Eigen::VectorXd& weights,
                                 double lambda) {
  const Eigen::Index f = X.rows();
  const Eigen::Index n = X.cols();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + f, f);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n + f, Y.rows());
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = std::sqrt(weights(i));
    A.row(i) = s * X.col(i).transpose();
    B.row(i) = s * Y.col(i).transpose();
  }
  A.bottomRows(f) = std::sqrt(lambda) * Eigen::MatrixXd::Identity(f, f);
  const Eigen::MatrixXd Wt = A.householderQr().solve(B);
  return Wt.transpose();
}

inline double relative_error(const ReadoutMatrix& actual, const ReadoutMatrix& expected) {
  return (actual - expected).norm() / expected.norm();
}

}  // namespace tf::esn::test
