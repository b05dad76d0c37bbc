#pragma once
// Input similarities of t-SNE (van der Maaten & Hinton 2008, eqs. 1 and the symmetrised
// p_ij = (p_{j|i} + p_{i|j}) / 2N): a Gaussian conditional per point whose precision
// beta_i = 1 / (2 sigma_i^2) is found by bisection so that its Shannon entropy
// H_i = -sum_j p_{j|i} ln p_{j|i} equals ln(perplexity).
#include <span>
#include <vector>

#include <Eigen/Core>

#include "tf/tsne/params.hpp"

namespace tf::tsne {

struct RowCalibration {
  double beta = 1.0;          ///< precision 1 / (2 sigma^2) of the Gaussian
  double entropy_nats = 0.0;  ///< H of the returned row
  int steps = 0;              ///< bisection steps used
};

/// p_out[j] = exp(-beta d2[j]) / sum, with beta bisected until |H - ln(perplexity)| <=
/// tolerance or max_steps. d2 are the squared distances to the candidate neighbours (the
/// point itself excluded). Stable for any distance scale (shifted by min d2).
RowCalibration calibrate_row(std::span<const double> squared_distances, double perplexity, double tolerance_nats,
                             int max_steps, std::span<double> p_out);

struct CalibrationSummary {
  std::vector<double> beta;          ///< per point
  std::vector<double> entropy_nats;  ///< per point
  double worst_entropy_error_nats = 0.0;
  int most_bisection_steps = 0;
};

/// Symmetric N x N P with zero diagonal summing to 1 (exact t-SNE).
struct DenseAffinities {
  Eigen::MatrixXd p;
  CalibrationSummary calibration;
};

/// Symmetric sparse P in compressed rows (columns sorted within a row), summing to 1.
struct SparseAffinities {
  int point_count = 0;
  std::vector<int> row_start;  ///< size N + 1
  std::vector<int> column;
  std::vector<double> value;
  CalibrationSummary calibration;
};

/// rows: N x D points. Conditionals over all other points.
DenseAffinities dense_affinities(const Eigen::MatrixXd& rows, const TsneParams& params);
/// Conditionals over the params.neighbour_count(N) nearest neighbours (exact search,
/// ties broken by index), then symmetrised.
SparseAffinities sparse_affinities(const Eigen::MatrixXd& rows, const TsneParams& params);
/// The nonzeros of a dense P (tests: the same P through both gradients).
SparseAffinities to_sparse(const Eigen::MatrixXd& p);

/// N x N squared Euclidean distances between rows.
Eigen::MatrixXd squared_distances(const Eigen::MatrixXd& rows);

}  // namespace tf::tsne
