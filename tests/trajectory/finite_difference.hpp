#pragma once
// Central-difference checks of the analytic derivative chains of a trajectory.
#include <gtest/gtest.h>

#include <string>

#include "tf/trajectory/trajectory.hpp"

namespace tf::trajectory::testing {

/// For every k, compares d^k/dt^k (analytic) with the central difference of the
/// (k-1)-th derivative at t: error O(h^2) + rounding, checked against a relative
/// tolerance. Position up to snap, yaw up to its 2nd derivative.
inline void expect_derivatives_match_finite_differences(const Trajectory& traj, double t_s,
                                                        const std::string& label,
                                                        double h_s = 1e-4, double tol = 2e-6) {
  const ReferencePoint plus = traj.sample(t_s + h_s);
  const ReferencePoint minus = traj.sample(t_s - h_s);
  const ReferencePoint mid = traj.sample(t_s);
  for (int k = 1; k < kPositionDerivatives; ++k) {
    const Eigen::Vector3d fd =
        (plus.position_derivative(k - 1) - minus.position_derivative(k - 1)) / (2.0 * h_s);
    const Eigen::Vector3d analytic = mid.position_derivative(k);
    EXPECT_LE((fd - analytic).norm(), tol * (1.0 + analytic.norm()))
        << label << ": position derivative " << k << " at t = " << t_s << "\n fd " << fd.transpose()
        << "\n analytic " << analytic.transpose();
  }
  for (int k = 1; k < kYawDerivatives; ++k) {
    const double fd = (plus.yaw_derivative(k - 1) - minus.yaw_derivative(k - 1)) / (2.0 * h_s);
    const double analytic = mid.yaw_derivative(k);
    EXPECT_LE(std::abs(fd - analytic), tol * (1.0 + std::abs(analytic)))
        << label << ": yaw derivative " << k << " at t = " << t_s;
  }
}

/// Values just before and just after t_s agree for position..snap and yaw..yaw'' .
inline void expect_continuous_at(const Trajectory& traj, double t_s, const std::string& label,
                                 double delta_s = 1e-8, double tol = 1e-5) {
  const ReferencePoint before = traj.sample(t_s - delta_s);
  const ReferencePoint after = traj.sample(t_s + delta_s);
  for (int k = 0; k < kPositionDerivatives; ++k) {
    EXPECT_LE((after.position_derivative(k) - before.position_derivative(k)).norm(),
              tol * (1.0 + after.position_derivative(k).norm()))
        << label << ": position derivative " << k << " jumps at t = " << t_s << ": "
        << before.position_derivative(k).transpose() << " -> "
        << after.position_derivative(k).transpose();
  }
  for (int k = 0; k < kYawDerivatives; ++k) {
    EXPECT_LE(std::abs(after.yaw_derivative(k) - before.yaw_derivative(k)),
              tol * (1.0 + std::abs(after.yaw_derivative(k))))
        << label << ": yaw derivative " << k << " jumps at t = " << t_s;
  }
  EXPECT_EQ(before.mode, after.mode) << label;
}

}  // namespace tf::trajectory::testing
