#pragma once
// Parameter checks shared by the controller parameter structs (private header).
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace tf::control::detail {

/// Symmetric (to 1e-12 relative) and positive definite, else std::invalid_argument
/// "<name>: expected a symmetric positive definite matrix ...".
inline void require_spd(const Eigen::Matrix3d& M, const std::string& name) {
  if (!M.allFinite()) {
    throw std::invalid_argument(name + ": expected finite entries");
  }
  if ((M - M.transpose()).norm() > 1e-12 * (1.0 + M.norm())) {
    throw std::invalid_argument(name + ": expected a symmetric matrix");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M, Eigen::EigenvaluesOnly);
  if (!(eig.eigenvalues().minCoeff() > 0.0)) {
    throw std::invalid_argument(name + ": expected positive definite, smallest eigenvalue is " +
                                std::to_string(eig.eigenvalues().minCoeff()));
  }
}

inline void require_positive(double v, const std::string& name) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(name + ": expected finite > 0, got " + std::to_string(v));
  }
}

inline void require_in_range(double v, double lo, double hi, const std::string& name) {
  if (!(v >= lo && v <= hi)) {
    throw std::invalid_argument(name + ": expected in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got " + std::to_string(v));
  }
}

inline void require_dt(double dt_s, const char* who) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument(std::string(who) + ": dt_s must be finite and >= 0, got " +
                                std::to_string(dt_s));
  }
}

}  // namespace tf::control::detail
