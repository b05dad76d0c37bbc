// The log-map attitude error (4.11) turns the short way from any attitude: from 179 deg
// off about a tilted axis, the drone rotates back through the short side, the error
// decreasing from the start and never passing through 180 deg; then it settles.
//
// Flown by the log-map and the adaptive law with the large-error deviations of
// AdaptiveGeometricParams (libs/control/README.md, "Large attitude errors"):
//  - thrust blend (default on): T = sigma |f| + (1 - sigma) min(|f|, m_bar g) for a body
//    thrust axis more than 45 deg from f. With T = |f| (4.7) the inverted, falling drone
//    held the collective at its cap, thrust-first allocation left ~10 % for torque and it
//    swung +-160 deg without braking.
//  - attitude_error_saturation_rad = 0.5: the proportional term saturated, so the turn
//    rate stays ~11 rad/s and the rotors (20/30 ms lag) can brake it; unsaturated the
//    drone reached 36 rad/s and overshot by ~3 rad.
//  - yaw bandwidth 10 rad/s instead of 40: the drag-torque yaw authority is ~20x below
//    roll/pitch; a 40 rad/s yaw loop saturated on the ~40 deg heading part of the error
//    and its J_l^-T coupling kept the roll/pitch loop in a ~1 rad limit cycle.
// The scenario file has no keys for the last two yet (loader), so they are set here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "sim_test_support.hpp"
#include "tf/control/adaptive_geometric_controller.hpp"
#include "tf/control/gain_condition.hpp"
#include "tf/math/so3.hpp"
#include "tf/trajectory/hover.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// The flip file's adaptive/log-map parameters (w_n 40 rad/s) with the proportional term
/// saturated at 0.5 rad and the yaw axis at 10 rad/s (c re-derived as half of (4.19)).
tf::control::AdaptiveGeometricParams recovery_params(tf::control::AdaptiveGeometricParams p) {
  constexpr double kFileBandwidthRadps = 40.0, kYawBandwidthRadps = 10.0;
  const double q = kYawBandwidthRadps / kFileBandwidthRadps;
  p.Kr_Nm_per_rad(2, 2) *= q * q;
  p.Kw_Nms_per_rad(2, 2) *= q;
  p.attitude_error_saturation_rad = 0.5;
  tf::control::GainConditionInputs g;
  g.Kr = p.Kr_Nm_per_rad;
  g.Kw = p.Kw_Nms_per_rad;
  g.inertia_min_eigenvalue_kgm2 = p.gain_check_inertia_min_eigenvalue_kgm2;
  g.inertia_max_eigenvalue_kgm2 = p.gain_check_inertia_max_eigenvalue_kgm2;
  p.c_per_s = std::min(p.c_per_s, 0.5 * tf::control::evaluate_gain_condition(g).c_max);
  return p;
}

class LargeAttitudeError : public ::testing::TestWithParam<std::string> {};

TEST_P(LargeAttitudeError, ConvergesTheShortWayFrom179Degrees) {
  auto spec = tf::sim::test::load_shipped_scenario("thesis-4.6.2-flip");
  const Eigen::Vector3d hover_ned_m(0, 0, -100);  // room to fall while upside down
  spec.duration_s = 4.0;
  spec.trajectory = std::make_shared<tf::trajectory::HoverTrajectory>(hover_ned_m, 0.0);
  const double angle_rad = 179.0 * kDeg;
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, 0.5).normalized();
  spec.initial_state.position_ned_m = hover_ned_m;
  spec.initial_state.R_ned_from_body = tf::math::so3_exp(angle_rad * axis);

  const auto file_make = spec.controllers.make;
  spec.controllers.make = [file_make](const std::string& name) -> std::unique_ptr<tf::control::Controller> {
    auto base = file_make(name);
    const auto* adaptive = dynamic_cast<const tf::control::AdaptiveGeometricController*>(base.get());
    if (adaptive == nullptr) return base;
    return std::make_unique<tf::control::AdaptiveGeometricController>(recovery_params(adaptive->params()));
  };
  spec.controllers.make_for_run = nullptr;  // ControllerRole then uses `make`

  const auto run = tf::sim::run_embedded(spec, GetParam(), spec.seed);
  ASSERT_TRUE(run.metrics.finite);
  const auto& rows = run.rows;
  EXPECT_NEAR(rows.front().attitude_error_angle_rad, angle_rad, 0.01);

  double max_error_rad = 0.0;
  double converged_at_s = -1.0;
  for (const auto& r : rows) {
    max_error_rad = std::max(max_error_rad, r.attitude_error_angle_rad);
    if (converged_at_s < 0.0 && r.attitude_error_angle_rad < 0.01) converged_at_s = r.time_s;
    // Short way: while the body is still more than 90 deg from level, its rotation vector
    // stays on the initial axis's side (within 30 deg; it turns a little because the slow
    // yaw part lags the tilt). Unwinding the long way would pass 180 deg and flip it.
    const Eigen::Vector3d phi = tf::math::so3_log(r.truth.R_ned_from_body);
    if (phi.norm() > 0.5 * std::numbers::pi) {
      ASSERT_GT(phi.normalized().dot(axis), std::cos(30.0 * kDeg)) << "t = " << r.time_s << ", phi = " << phi.transpose();
    }
  }
  EXPECT_LT(max_error_rad, 179.5 * kDeg);
  ASSERT_GT(converged_at_s, 0.0) << "attitude error never below 0.01 rad";
  EXPECT_LT(converged_at_s, 2.0);
  EXPECT_LT(tf::sim::test::max_attitude_error_rad(rows, converged_at_s, 1e9), 0.02);

  // The error decreases from the start (the short way), not after first growing.
  const double after_50ms = rows[25].attitude_error_angle_rad;  // 500 Hz control
  EXPECT_LT(after_50ms, rows.front().attitude_error_angle_rad);
}

INSTANTIATE_TEST_SUITE_P(LogMapAndAdaptive, LargeAttitudeError, ::testing::Values("logmap", "adaptive"));

}  // namespace
