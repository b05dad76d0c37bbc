#include "tf/dataset/dataset_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include "tf/dynamics/mixer.hpp"

namespace tf::dataset {
namespace {

Percentiles percentiles(std::vector<double> x) {
  Percentiles p;
  if (x.empty()) return p;
  std::sort(x.begin(), x.end());
  auto at = [&](double q) { return x[std::min(x.size() - 1, static_cast<std::size_t>(q * static_cast<double>(x.size())))]; };
  p.p50 = at(0.5);
  p.p95 = at(0.95);
  p.max = x.back();
  return p;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const auto n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= n;
  mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

}  // namespace

DatasetStatistics dataset_statistics(const FeatureTable& t) {
  namespace col = column;
  if (t.rows() < 2 || t.label_count() != 4 || t.feature_count() < col::kBaseFeatures)
    throw std::invalid_argument("dataset_statistics: need >= 2 rows, the (3.1) features and 4 labels");
  DatasetStatistics s;
  s.rows = t.rows();
  std::vector<double> speed, acc, tilt;
  std::array<std::vector<double>, 3> wdot, tau;
  std::size_t saturated = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    speed.push_back(std::hypot(t.feature(r, col::kVelocityNed), t.feature(r, col::kVelocityNed + 1),
                               t.feature(r, col::kVelocityNed + 2)));
    acc.push_back(std::hypot(t.feature(r, col::kAccelerationNed), t.feature(r, col::kAccelerationNed + 1)));
    // ZYX Euler: the body z axis makes cos(tilt) = cos(roll) cos(pitch) with the vertical.
    tilt.push_back(std::acos(std::clamp(std::cos(t.feature(r, col::kRoll)) * std::cos(t.feature(r, col::kPitch)), -1.0, 1.0)) *
                   180.0 / std::numbers::pi);
    bool sat = false;
    for (std::size_t j = 0; j < 4; ++j) sat |= t.label(r, j) <= 1e-3 || t.label(r, j) >= 1.0 - 1e-3;
    saturated += sat ? 1 : 0;
    for (std::size_t a = 0; a < 3; ++a) {
      const auto& sign = a == 0 ? dynamics::kRollSign : a == 1 ? dynamics::kPitchSign : dynamics::kYawSign;
      double c = 0.0;
      for (std::size_t j = 0; j < 4; ++j) c += sign[j] * t.label(r, j);
      wdot[a].push_back(t.feature(r, col::kAngularAccelBody + a));
      tau[a].push_back(c);
    }
  }
  s.speed_mps = percentiles(speed);
  s.horizontal_acceleration_mps2 = percentiles(acc);
  s.tilt_deg = percentiles(tilt);
  s.saturated_fraction = static_cast<double>(saturated) / static_cast<double>(t.rows());
  for (std::size_t a = 0; a < 3; ++a) s.pcc_angular_acceleration_vs_command[a] = pearson(wdot[a], tau[a]);
  {
    std::vector<double> u(t.labels.begin(), t.labels.end());
    double mean = 0.0, var = 0.0, change = 0.0;
    for (double v : u) mean += v / static_cast<double>(u.size());
    for (double v : u) var += (v - mean) * (v - mean) / static_cast<double>(u.size() - 1);
    for (std::size_t i = 4; i < t.labels.size(); ++i) change += std::abs(t.labels[i] - t.labels[i - 4]);
    std::sort(u.begin(), u.end());
    const auto at = [&](double q) { return u[std::min(u.size() - 1, static_cast<std::size_t>(q * static_cast<double>(u.size())))]; };
    s.command_p05 = at(0.05);
    s.command_p50 = at(0.5);
    s.command_p95 = at(0.95);
    s.command_sd = std::sqrt(var);
    s.command_change_mean_abs = change / static_cast<double>(t.labels.size() - 4);
  }

  // Best affine map features -> labels (least squares, features standardised for
  // conditioning), from the (3.1) features (and altitude) only: the rotor speeds
  // (FeatureOptions::rotor_speed_feature) would let a linear map copy the rotor state and
  // hide how nonlinear the flight is.
  std::vector<std::size_t> columns;
  for (std::size_t c = 0; c < t.feature_count(); ++c)
    if (!t.feature_names[c].starts_with("rotor")) columns.push_back(c);
  const auto n = static_cast<Eigen::Index>(t.rows());
  const auto f = static_cast<Eigen::Index>(columns.size());
  Eigen::MatrixXd X(n, f + 1);
  Eigen::MatrixXd Y(n, 4);
  for (Eigen::Index r = 0; r < n; ++r) {
    for (Eigen::Index c = 0; c < f; ++c)
      X(r, c) = t.feature(static_cast<std::size_t>(r), columns[static_cast<std::size_t>(c)]);
    X(r, f) = 1.0;
    for (Eigen::Index j = 0; j < 4; ++j) Y(r, j) = t.label(static_cast<std::size_t>(r), static_cast<std::size_t>(j));
  }
  for (Eigen::Index c = 0; c < f; ++c) {
    const double mean = X.col(c).mean();
    const double sd = std::sqrt((X.col(c).array() - mean).square().mean());
    X.col(c) = (X.col(c).array() - mean) / (sd > 0 ? sd : 1.0);
  }
  const Eigen::MatrixXd B = X.colPivHouseholderQr().solve(Y);
  const Eigen::MatrixXd E = Y - X * B;
  double r2 = 0.0;
  for (Eigen::Index j = 0; j < 4; ++j) {
    const double var = (Y.col(j).array() - Y.col(j).mean()).square().sum();
    r2 += var > 0 ? 1.0 - E.col(j).squaredNorm() / var : 1.0;
  }
  s.affine_r2 = r2 / 4.0;
  s.affine_mean_abs_residual = E.array().abs().mean();
  return s;
}

std::string format_statistics(const DatasetStatistics& s) {
  std::ostringstream o;
  o.precision(4);
  auto p = [&](const char* name, const Percentiles& x) {
    o << name << "_p50 " << x.p50 << "\n" << name << "_p95 " << x.p95 << "\n" << name << "_max " << x.max << "\n";
  };
  p("speed_mps", s.speed_mps);
  p("horizontal_acceleration_mps2", s.horizontal_acceleration_mps2);
  p("tilt_deg", s.tilt_deg);
  o << "saturated_fraction " << s.saturated_fraction << "\n";
  o << "command_p05 " << s.command_p05 << "\ncommand_p50 " << s.command_p50 << "\ncommand_p95 " << s.command_p95
    << "\ncommand_sd " << s.command_sd << "\ncommand_change_mean_abs " << s.command_change_mean_abs << "\n";
  o << "pcc_wdot_vs_command_roll " << s.pcc_angular_acceleration_vs_command[0] << "\npcc_wdot_vs_command_pitch "
    << s.pcc_angular_acceleration_vs_command[1] << "\npcc_wdot_vs_command_yaw " << s.pcc_angular_acceleration_vs_command[2]
    << "\n";
  o << "affine_fit_r2 " << s.affine_r2 << "\naffine_fit_mean_abs_residual " << s.affine_mean_abs_residual << "\n";
  return o.str();
}

}  // namespace tf::dataset
