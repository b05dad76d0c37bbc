#include "tf/tsne/affinities.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

namespace tf::tsne {
namespace {

void summarise(CalibrationSummary& summary, int point, const RowCalibration& row, double target_nats) {
  summary.beta[static_cast<std::size_t>(point)] = row.beta;
  summary.entropy_nats[static_cast<std::size_t>(point)] = row.entropy_nats;
  summary.worst_entropy_error_nats =
      std::max(summary.worst_entropy_error_nats, std::abs(row.entropy_nats - target_nats));
  summary.most_bisection_steps = std::max(summary.most_bisection_steps, row.steps);
}

CalibrationSummary sized_summary(Eigen::Index n) {
  CalibrationSummary s;
  s.beta.assign(static_cast<std::size_t>(n), 0.0);
  s.entropy_nats.assign(static_cast<std::size_t>(n), 0.0);
  return s;
}

}  // namespace

RowCalibration calibrate_row(std::span<const double> squared_distances, double perplexity, double tolerance_nats,
                             int max_steps, std::span<double> p_out) {
  const std::size_t n = squared_distances.size();
  const double target = std::log(perplexity);
  const double d2_min = *std::min_element(squared_distances.begin(), squared_distances.end());
  // Start from beta = 1 / mean shifted distance so that the first guess is of the right
  // order for any data scale.
  double mean_shifted = 0.0;
  for (const double d2 : squared_distances) mean_shifted += d2 - d2_min;
  mean_shifted /= static_cast<double>(n);
  RowCalibration result;
  result.beta = mean_shifted > 0.0 ? 1.0 / mean_shifted : 1.0;
  double beta_lo = 0.0;
  double beta_hi = std::numeric_limits<double>::infinity();
  for (int step = 1; step <= max_steps; ++step) {
    // p_j ~ exp(-beta (d2_j - d2_min)); H = ln(sum) + beta <d2 - d2_min>_p.
    double sum = 0.0;
    double weighted = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double shifted = squared_distances[j] - d2_min;
      const double p = std::exp(-result.beta * shifted);
      p_out[j] = p;
      sum += p;
      weighted += p * shifted;
    }
    result.entropy_nats = std::log(sum) + result.beta * weighted / sum;
    result.steps = step;
    for (std::size_t j = 0; j < n; ++j) p_out[j] /= sum;
    const double error = result.entropy_nats - target;
    if (std::abs(error) <= tolerance_nats) break;
    if (error > 0.0) {  // too flat: sharpen
      beta_lo = result.beta;
      result.beta = std::isinf(beta_hi) ? result.beta * 2.0 : 0.5 * (result.beta + beta_hi);
    } else {
      beta_hi = result.beta;
      result.beta = 0.5 * (result.beta + beta_lo);
    }
  }
  return result;
}

Eigen::MatrixXd squared_distances(const Eigen::MatrixXd& rows) {
  const Eigen::Index n = rows.rows();
  Eigen::MatrixXd d2(n, n);
  const Eigen::MatrixXd points = rows.transpose();  // one contiguous column per point
  // Direct differences (not |a|^2 + |b|^2 - 2ab): no cancellation, exact zeros for
  // duplicates, and symmetric bit for bit.
  for (Eigen::Index i = 0; i < n; ++i) {
    d2(i, i) = 0.0;
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double value = (points.col(i) - points.col(j)).squaredNorm();
      d2(i, j) = value;
      d2(j, i) = value;
    }
  }
  return d2;
}

DenseAffinities dense_affinities(const Eigen::MatrixXd& rows, const TsneParams& params) {
  const Eigen::Index n = rows.rows();
  params.validate_for(static_cast<int>(n));
  const Eigen::MatrixXd d2 = squared_distances(rows);
  DenseAffinities out;
  out.calibration = sized_summary(n);
  Eigen::MatrixXd conditional = Eigen::MatrixXd::Zero(n, n);  // row i: p_{j|i}
  std::vector<double> distances(static_cast<std::size_t>(n - 1));
  std::vector<double> p(static_cast<std::size_t>(n - 1));
  for (Eigen::Index i = 0; i < n; ++i) {
    std::size_t c = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (j != i) distances[c++] = d2(i, j);
    }
    const RowCalibration row =
        calibrate_row(distances, params.perplexity, params.entropy_tolerance_nats, params.max_bisection_steps, p);
    summarise(out.calibration, static_cast<int>(i), row, std::log(params.perplexity));
    c = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (j != i) conditional(i, j) = p[c++];
    }
  }
  out.p = (conditional + conditional.transpose()) / (2.0 * static_cast<double>(n));
  return out;
}

namespace {

SparseAffinities from_triplets(int n, std::vector<std::tuple<int, int, double>> triplets) {
  std::sort(triplets.begin(), triplets.end(), [](const auto& a, const auto& b) {
    return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
  });
  SparseAffinities out;
  out.point_count = n;
  out.row_start.assign(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t t = 0; t < triplets.size();) {
    const auto [i, j, v0] = triplets[t];
    double v = v0;
    std::size_t u = t + 1;
    while (u < triplets.size() && std::get<0>(triplets[u]) == i && std::get<1>(triplets[u]) == j) {
      v += std::get<2>(triplets[u]);
      ++u;
    }
    out.column.push_back(j);
    out.value.push_back(v);
    ++out.row_start[static_cast<std::size_t>(i) + 1];
    t = u;
  }
  std::partial_sum(out.row_start.begin(), out.row_start.end(), out.row_start.begin());
  return out;
}

}  // namespace

SparseAffinities sparse_affinities(const Eigen::MatrixXd& rows, const TsneParams& params) {
  const int n = static_cast<int>(rows.rows());
  params.validate_for(n);
  const int k = params.neighbour_count(n);
  std::vector<std::tuple<int, int, double>> triplets;
  triplets.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(k) * 2);
  CalibrationSummary calibration = sized_summary(n);
  std::vector<std::pair<double, int>> candidates(static_cast<std::size_t>(n - 1));
  std::vector<double> distances(static_cast<std::size_t>(k));
  std::vector<double> p(static_cast<std::size_t>(k));
  const double scale = 1.0 / (2.0 * n);
  const Eigen::MatrixXd points = rows.transpose();  // one contiguous column per point
  for (int i = 0; i < n; ++i) {
    std::size_t c = 0;
    for (int j = 0; j < n; ++j) {
      if (j != i) candidates[c++] = {(points.col(i) - points.col(j)).squaredNorm(), j};
    }
    // Exact k nearest, ties by index: deterministic whatever the sort algorithm.
    std::partial_sort(candidates.begin(), candidates.begin() + k, candidates.end());
    for (int m = 0; m < k; ++m) distances[static_cast<std::size_t>(m)] = candidates[static_cast<std::size_t>(m)].first;
    const RowCalibration row =
        calibrate_row(distances, params.perplexity, params.entropy_tolerance_nats, params.max_bisection_steps, p);
    summarise(calibration, i, row, std::log(params.perplexity));
    for (int m = 0; m < k; ++m) {
      const int j = candidates[static_cast<std::size_t>(m)].second;
      const double v = p[static_cast<std::size_t>(m)] * scale;
      triplets.emplace_back(i, j, v);  // (p_{j|i} + p_{i|j}) / 2N, both halves
      triplets.emplace_back(j, i, v);
    }
  }
  SparseAffinities out = from_triplets(n, std::move(triplets));
  out.calibration = std::move(calibration);
  return out;
}

SparseAffinities to_sparse(const Eigen::MatrixXd& p) {
  const int n = static_cast<int>(p.rows());
  std::vector<std::tuple<int, int, double>> triplets;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i != j && p(i, j) != 0.0) triplets.emplace_back(i, j, p(i, j));
    }
  }
  return from_triplets(n, std::move(triplets));
}

}  // namespace tf::tsne
