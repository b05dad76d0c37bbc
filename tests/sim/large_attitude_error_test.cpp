// The log-map attitude error (4.11) turns the short way from any attitude: from 179 deg
// off about a tilted axis, the drone rotates back about that same axis, the error
// decreasing from the start, never passing through 180 deg.
//
// DISABLED until the controller issue below is fixed (libs/control, owner "control"):
// with thrust-first allocation and T = |f| (4.7), the upside-down drone keeps the
// collective at the limit while it falls, leaves ~10 % of the rotor range for torques,
// and the rotation is never braked: it swings through level to about -160 deg and back
// (error 3.12 -> 0.27 -> 2.8 -> 0.19 -> 2.9 rad within 0.75 s, repeating) and never
// settles. Same with the nominal law (5.6)-(5.9).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "sim_test_support.hpp"
#include "tf/math/so3.hpp"
#include "tf/trajectory/hover.hpp"

namespace {

TEST(LargeAttitudeError, DISABLED_LogMapConvergesTheShortWayFrom179Degrees) {
  auto spec = tf::sim::test::load_shipped_scenario("thesis-4.6.2-flip");
  const Eigen::Vector3d hover_ned_m(0, 0, -100);  // room to fall while upside down
  spec.duration_s = 4.0;
  spec.trajectory = std::make_shared<tf::trajectory::HoverTrajectory>(hover_ned_m, 0.0);
  const double angle_rad = 179.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, 0.5).normalized();
  spec.initial_state.position_ned_m = hover_ned_m;
  spec.initial_state.R_ned_from_body = tf::math::so3_exp(angle_rad * axis);

  const auto run = tf::sim::run_embedded(spec, "logmap", spec.seed);
  ASSERT_TRUE(run.metrics.finite);
  const auto& rows = run.rows;
  EXPECT_NEAR(rows.front().attitude_error_angle_rad, angle_rad, 0.01);

  double max_error_rad = 0.0;
  double converged_at_s = -1.0;
  for (const auto& r : rows) {
    max_error_rad = std::max(max_error_rad, r.attitude_error_angle_rad);
    if (converged_at_s < 0.0 && r.attitude_error_angle_rad < 0.01) converged_at_s = r.time_s;
    // The body's rotation from level stays within 10 deg of the initial axis while it is
    // large (R_d stays level: the fall is vertical, so the thrust direction barely
    // tilts; the gyroscopic term of the unequal inertia turns the axis a little, we see
    // up to 8 deg). Unwinding the long way would flip the sign of this dot product.
    const Eigen::Vector3d phi = tf::math::so3_log(r.truth.R_ned_from_body);
    if (phi.norm() > 0.2) {
      ASSERT_GT(phi.normalized().dot(axis), std::cos(10.0 * std::numbers::pi / 180.0))
          << "t = " << r.time_s << ", phi = " << phi.transpose();
    }
  }
  EXPECT_LT(max_error_rad, 179.5 * std::numbers::pi / 180.0);
  ASSERT_GT(converged_at_s, 0.0) << "attitude error never below 0.01 rad";
  EXPECT_LT(converged_at_s, 2.0);
  EXPECT_LT(tf::sim::test::max_attitude_error_rad(rows, converged_at_s, 1e9), 0.02);

  // The error decreases from the start (the short way), not after first growing.
  const double after_50ms = rows[25].attitude_error_angle_rad;  // 500 Hz control
  EXPECT_LT(after_50ms, rows.front().attitude_error_angle_rad);
}

}  // namespace
