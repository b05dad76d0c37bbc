#pragma once
// The checks behind every parameter struct's validate(): each throws
// std::invalid_argument("<field>: expected <what>, got <value>"). One copy for all
// libraries, so every message reads the same way. Field names are string_views, so a
// passing check never allocates (they run inside allocation-free steps too).
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace tf::params {

/// Throws std::invalid_argument("<field>: expected <expected>, got <value>").
template <typename T>
[[noreturn]] void fail_range(std::string_view field, std::string_view expected, const T& value) {
  std::ostringstream msg;
  msg.precision(17);
  msg << field << ": expected " << expected << ", got " << value;
  throw std::invalid_argument(msg.str());
}
/// Same, under the shorter name the disturbance library uses.
template <typename T>
[[noreturn]] void fail(std::string_view field, std::string_view expected, const T& value) {
  fail_range(field, expected, value);
}

/// Finite and lo < value <= hi.
inline void require_open_closed(std::string_view field, double value, double lo, double hi) {
  if (!std::isfinite(value) || !(value > lo) || !(value <= hi)) {
    std::ostringstream range;
    range << "a finite value in (" << lo << ", " << hi << "]";
    fail_range(field, range.str(), value);
  }
}

/// Finite and lo <= value <= hi.
inline void require_closed(std::string_view field, double value, double lo, double hi) {
  if (!std::isfinite(value) || !(value >= lo) || !(value <= hi)) {
    std::ostringstream range;
    range << "a finite value in [" << lo << ", " << hi << "]";
    fail_range(field, range.str(), value);
  }
}

/// lo <= value <= hi for integers.
inline void require_int(std::string_view field, std::int64_t value, std::int64_t lo, std::int64_t hi) {
  if (value < lo || value > hi) {
    std::ostringstream range;
    range << "an integer in [" << lo << ", " << hi << "]";
    fail_range(field, range.str(), value);
  }
}

inline void require_finite(std::string_view field, double value) {
  if (!std::isfinite(value)) fail_range(field, "a finite value", value);
}
inline void require_positive(std::string_view field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) fail_range(field, "finite and > 0", value);
}
inline void require_non_negative(std::string_view field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) fail_range(field, "finite and >= 0", value);
}
/// >= 0 and not NaN; +infinity allowed ("forever" durations, "no cap" limits).
inline void require_non_negative_or_inf(std::string_view field, double value) {
  if (!(value >= 0.0)) fail_range(field, ">= 0 (or +inf)", value);
}

namespace detail {
template <class Check>
void for_each_axis(std::string_view field, const Eigen::Vector3d& v, Check check) {
  for (Eigen::Index i = 0; i < 3; ++i) {
    check(std::string(field) + "[" + std::to_string(i) + "]", v(i));
  }
}
}  // namespace detail

inline void require_finite(std::string_view field, const Eigen::Vector3d& v) {
  if (!v.allFinite()) detail::for_each_axis(field, v, [](std::string_view f, double x) { require_finite(f, x); });
}
inline void require_positive(std::string_view field, const Eigen::Vector3d& v) {
  detail::for_each_axis(field, v, [](std::string_view f, double x) { require_positive(f, x); });
}
inline void require_non_negative(std::string_view field, const Eigen::Vector3d& v) {
  detail::for_each_axis(field, v, [](std::string_view f, double x) { require_non_negative(f, x); });
}

/// Finite, symmetric (to 1e-12 relative) and positive definite: gain matrices and
/// inertia estimates.
inline void require_spd(std::string_view field, const Eigen::Matrix3d& m) {
  if (!m.allFinite()) fail_range(field, "a finite matrix", m.norm());
  const double asymmetry = (m - m.transpose()).norm();
  if (asymmetry > 1e-12 * (1.0 + m.norm()))
    fail_range(std::string(field) + " (|M - M^T|)", "a symmetric matrix (<= 1e-12 (1 + |M|))", asymmetry);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m, Eigen::EigenvaluesOnly);
  const double smallest = eig.eigenvalues().minCoeff();
  if (!(smallest > 0.0)) fail_range(std::string(field) + " (smallest eigenvalue)", "> 0 (positive definite)", smallest);
}

/// Calls p.validate() and passes p on, so constructors can validate in their
/// member-initialiser lists.
template <class Params>
Params validated(Params p) {
  p.validate();
  return p;
}

}  // namespace tf::params
