#pragma once
// Scalar coefficient functions shared by exp, log and the Jacobians (private header).
//
// Every SO(3) formula used here has the form  c0 I + c1 hat(phi) + c2 hat(phi)^2  where
// the c's are even functions of the angle theta = |phi| with removable singularities
// at 0. Below kSeriesAngle_rad the closed forms lose digits to cancellation (for
// example 1 - cos(theta)), so we switch to their Taylor series. The series are
// truncated after the theta^6 term; at theta = 1e-2 the first omitted term is below
// 1e-20, far under double precision.
#include <cmath>

namespace tf::math::detail {

inline constexpr double kSeriesAngle_rad = 1e-2;

/// sin(theta) / theta.
inline double sinc(double theta) {
  if (theta < kSeriesAngle_rad) {
    const double t2 = theta * theta;
    return 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0));
  }
  return std::sin(theta) / theta;
}

/// (1 - cos(theta)) / theta^2, computed as 2 sin^2(theta/2) / theta^2 to avoid the
/// cancellation in 1 - cos(theta).
inline double one_minus_cos_over_theta2(double theta) {
  if (theta < kSeriesAngle_rad) {
    const double t2 = theta * theta;
    return 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0));
  }
  const double s = std::sin(0.5 * theta);
  return 2.0 * s * s / (theta * theta);
}

/// (theta - sin(theta)) / theta^3.
inline double theta_minus_sin_over_theta3(double theta) {
  if (theta < kSeriesAngle_rad) {
    const double t2 = theta * theta;
    return 1.0 / 6.0 - t2 / 120.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0));
  }
  return (theta - std::sin(theta)) / (theta * theta * theta);
}

/// (1 - (theta/2) cot(theta/2)) / theta^2, the hat^2 coefficient of J_l^-1 (2.11).
/// Singular at theta = 2 pi k, k != 0.
inline double inverse_jacobian_coefficient(double theta) {
  if (theta < kSeriesAngle_rad) {
    const double t2 = theta * theta;
    return 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0 + t2 * t2 * t2 / 1209600.0;
  }
  const double half = 0.5 * theta;
  return (1.0 - half * std::cos(half) / std::sin(half)) / (theta * theta);
}

/// theta / sin(theta) for the log map, valid for theta in [0, pi).
inline double theta_over_sin(double theta) {
  if (theta < kSeriesAngle_rad) {
    const double t2 = theta * theta;
    return 1.0 + t2 / 6.0 + 7.0 * t2 * t2 / 360.0 + 31.0 * t2 * t2 * t2 / 15120.0;
  }
  return theta / std::sin(theta);
}

}  // namespace tf::math::detail
