// Minimum-snap piecewise 7th-order polynomials, see minimum_snap.hpp for the method.
#include "tf/trajectory/minimum_snap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/QR>

namespace tf::trajectory {
namespace {

constexpr int kCoefficients = 8;  // 7th order
constexpr int kOutputs = 4;       // x, y, z, yaw
using Row = Eigen::Matrix<double, 1, kCoefficients>;

/// Falling factorial k (k-1) ... (k-n+1): the factor of s^(k-n) in d^n/ds^n s^k.
double falling_factorial(int k, int n) {
  double f = 1.0;
  for (int i = 0; i < n; ++i) {
    f *= static_cast<double>(k - i);
  }
  return f;
}

/// Row r with r * c = d^n/ds^n sum_k c_k s^k at s.
Row derivative_row(int n, double s) {
  Row r = Row::Zero();
  for (int k = n; k < kCoefficients; ++k) {
    r(k) = falling_factorial(k, n) * std::pow(s, k - n);
  }
  return r;
}

}  // namespace

void MinimumSnapParams::validate() const {
  if (waypoints.size() < 2) {
    throw std::invalid_argument("MinimumSnapParams.waypoints: need at least 2 waypoints, got " +
                                std::to_string(waypoints.size()));
  }
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (!waypoints[i].position_ned_m.allFinite() || !std::isfinite(waypoints[i].yaw_rad)) {
      throw std::invalid_argument("MinimumSnapParams.waypoints[" + std::to_string(i) +
                                  "] must be finite");
    }
  }
  if (!segment_durations_s.empty()) {
    if (segment_durations_s.size() != waypoints.size() - 1) {
      throw std::invalid_argument(
          "MinimumSnapParams.segment_durations_s: expected waypoints.size() - 1 = " +
          std::to_string(waypoints.size() - 1) + " entries, got " +
          std::to_string(segment_durations_s.size()));
    }
    for (std::size_t i = 0; i < segment_durations_s.size(); ++i) {
      if (!(segment_durations_s[i] > 0.0) || !std::isfinite(segment_durations_s[i])) {
        throw std::invalid_argument("MinimumSnapParams.segment_durations_s[" + std::to_string(i) +
                                    "] must be finite and > 0");
      }
    }
  }
  if (!(nominal_speed_mps > 0.0)) {
    throw std::invalid_argument("MinimumSnapParams.nominal_speed_mps must be > 0");
  }
  if (!(nominal_yaw_rate_radps > 0.0)) {
    throw std::invalid_argument("MinimumSnapParams.nominal_yaw_rate_radps must be > 0");
  }
  if (!(min_segment_duration_s > 0.0)) {
    throw std::invalid_argument("MinimumSnapParams.min_segment_duration_s must be > 0");
  }
  for (const auto& d : start_derivatives_ned) {
    if (!d.allFinite()) {
      throw std::invalid_argument("MinimumSnapParams.start_derivatives_ned must be finite");
    }
  }
  for (const auto& d : end_derivatives_ned) {
    if (!d.allFinite()) {
      throw std::invalid_argument("MinimumSnapParams.end_derivatives_ned must be finite");
    }
  }
}

std::vector<double> allocate_segment_durations(const std::vector<Waypoint>& waypoints,
                                               double nominal_speed_mps,
                                               double nominal_yaw_rate_radps,
                                               double min_segment_duration_s) {
  std::vector<double> durations;
  if (waypoints.size() < 2) {
    return durations;
  }
  durations.reserve(waypoints.size() - 1);
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const double distance = (waypoints[i + 1].position_ned_m - waypoints[i].position_ned_m).norm();
    const double yaw_change = std::abs(waypoints[i + 1].yaw_rad - waypoints[i].yaw_rad);
    durations.push_back(std::max({min_segment_duration_s, distance / nominal_speed_mps,
                                  yaw_change / nominal_yaw_rate_radps}));
  }
  return durations;
}

MinimumSnapTrajectory::MinimumSnapTrajectory(const MinimumSnapParams& params) {
  params.validate();
  durations_s_ = params.segment_durations_s.empty()
                     ? allocate_segment_durations(params.waypoints, params.nominal_speed_mps,
                                                  params.nominal_yaw_rate_radps,
                                                  params.min_segment_duration_s)
                     : params.segment_durations_s;
  const int n_seg = static_cast<int>(durations_s_.size());
  segment_start_s_.assign(durations_s_.size() + 1, 0.0);
  for (std::size_t i = 0; i < durations_s_.size(); ++i) {
    segment_start_s_[i + 1] = segment_start_s_[i] + durations_s_[i];
  }

  const int n_unknowns = kCoefficients * n_seg;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n_unknowns, n_unknowns);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n_unknowns, kOutputs);
  int row = 0;
  auto put = [&](int seg, const Row& r) { A.block<1, kCoefficients>(row, kCoefficients * seg) += r; };
  auto waypoint_vector = [&](std::size_t i) {
    Eigen::Matrix<double, 1, kOutputs> w;
    w << params.waypoints[i].position_ned_m.transpose(), params.waypoints[i].yaw_rad;
    return w;
  };

  // Positions at both ends of every segment (2N equations).
  for (int i = 0; i < n_seg; ++i) {
    put(i, derivative_row(0, 0.0));
    b.row(row++) = waypoint_vector(static_cast<std::size_t>(i));
    put(i, derivative_row(0, 1.0));
    b.row(row++) = waypoint_vector(static_cast<std::size_t>(i) + 1);
  }
  // Derivatives 1..3 at the two end points (6 equations). Rows are multiplied by T^n so
  // that they are in normalised time: d^n q/ds^n = T^n d^n q/dt^n. Yaw ends at rest.
  const double T_first = durations_s_.front();
  const double T_last = durations_s_.back();
  for (int n = 1; n <= 3; ++n) {
    put(0, derivative_row(n, 0.0));
    b.block<1, 3>(row, 0) =
        std::pow(T_first, n) * params.start_derivatives_ned[static_cast<std::size_t>(n - 1)].transpose();
    ++row;
    put(n_seg - 1, derivative_row(n, 1.0));
    b.block<1, 3>(row, 0) =
        std::pow(T_last, n) * params.end_derivatives_ned[static_cast<std::size_t>(n - 1)].transpose();
    ++row;
  }
  // Continuity of derivatives 1..6 at interior waypoints (6 (N - 1) equations), written
  // as T_i^n (d^n/dt^n q_i(end) - d^n/dt^n q_{i+1}(start)) = 0.
  for (int i = 0; i + 1 < n_seg; ++i) {
    const double ratio = durations_s_[static_cast<std::size_t>(i)] /
                         durations_s_[static_cast<std::size_t>(i) + 1];
    for (int n = 1; n <= 6; ++n) {
      put(i, derivative_row(n, 1.0));
      put(i + 1, -std::pow(ratio, n) * derivative_row(n, 0.0));
      ++row;  // right-hand side stays zero
    }
  }
  if (row != n_unknowns) {
    throw std::logic_error("MinimumSnapTrajectory: equation count mismatch");
  }

  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < n_unknowns) {
    throw std::invalid_argument("MinimumSnapTrajectory: singular system (rank " +
                                std::to_string(qr.rank()) + " of " + std::to_string(n_unknowns) +
                                "); check segment durations");
  }
  const Eigen::MatrixXd c = qr.solve(b);
  const double residual = (A * c - b).norm();
  if (!(residual <= 1e-8 * (1.0 + b.norm()))) {
    throw std::invalid_argument("MinimumSnapTrajectory: ill-conditioned system (residual " +
                                std::to_string(residual) + "); check segment durations");
  }
  coefficients_.resize(durations_s_.size());
  for (int i = 0; i < n_seg; ++i) {
    coefficients_[static_cast<std::size_t>(i)] = c.block<kCoefficients, kOutputs>(kCoefficients * i, 0);
  }
}

ReferencePoint MinimumSnapTrajectory::sample(double t_s) const {
  const double t_end = segment_start_s_.back();
  const bool after_end = t_s > t_end;
  const double t = std::clamp(t_s, 0.0, t_end);
  // Segment i with start_i <= t < start_{i+1} (the last one for t == t_end).
  const auto it = std::upper_bound(segment_start_s_.begin(), segment_start_s_.end() - 1, t);
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - segment_start_s_.begin()) - 1));
  const double T = durations_s_[i];
  const double s = (t - segment_start_s_[i]) / T;
  const SegmentCoefficients& c = coefficients_[i];

  ReferencePoint ref;
  double inv_T_pow = 1.0;
  for (int n = 0; n < kPositionDerivatives; ++n) {
    const Eigen::Matrix<double, 1, kOutputs> value = derivative_row(n, s) * c * inv_T_pow;
    if (n == 0 || !after_end) {
      ref.position_derivative(n) = value.head<3>().transpose();
    }
    if (n < kYawDerivatives && (n == 0 || !after_end)) {
      ref.yaw_derivative(n) = value(3);
    }
    inv_T_pow /= T;
  }
  return ref;
}

double segment_snap_cost(const MinimumSnapTrajectory::SegmentCoefficients& c, double duration_s) {
  // snap(t) = T^-4 q''''(s) with q''''(s) = sum_{j=0..3} a_j s^j, a_j = (j+4)!/j! c_{j+4};
  // int_0^T snap^2 dt = T^-7 int_0^1 q''''^2 ds = T^-7 sum_{j,l} a_j a_l / (j + l + 1).
  double cost = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    double a[4];
    for (int j = 0; j < 4; ++j) {
      a[j] = falling_factorial(j + 4, 4) * c(j + 4, axis);
    }
    for (int j = 0; j < 4; ++j) {
      for (int l = 0; l < 4; ++l) {
        cost += a[j] * a[l] / static_cast<double>(j + l + 1);
      }
    }
  }
  return cost / std::pow(duration_s, 7);
}

double MinimumSnapTrajectory::snap_cost() const {
  double cost = 0.0;
  for (std::size_t i = 0; i < coefficients_.size(); ++i) {
    cost += segment_snap_cost(coefficients_[i], durations_s_[i]);
  }
  return cost;
}

}  // namespace tf::trajectory
