// Thesis 4.6.3: the elliptical helix with a jump of the inertia (10 s, 51x nominal:
// diag(0.0030, 0.0037, 0.0051) kg m^2) and of the mass (20 s to 0.093 kg).
//
// ThesisJumps...: the thesis claim. The adaptive law keeps the error bounded (mm) while
// the log-map law without adaptation ([95]) loses the attitude loop after the jump. This
// needs the deviation scale_attitude_gains_with_inertia_estimate (K_r, K_w scheduled with
// J_bar, (4.18) extended by the matching regressor; libs/control README): with fixed
// K_r, K_w sized for the nominal J the loop keeps w_n / sqrt(51) and zeta / sqrt(51)
// after the jump and every law diverges, and (4.18) alone (desired accelerations only)
// moved J_bar_xx by 2 % in 2 s. Settings not in the scenario file's keys yet (loader) are
// set here: scheduling on, gamma_inertia 0.02 (0.01 and 0.05 give the same result; 0.001
// to 0.005 too slow), yaw bandwidth 10 rad/s (40 rad/s on the drag-torque yaw axis
// saturates, J_bar_zz then hops between its projection bounds and the heading error grew
// to 0.85 rad before roll/pitch failed at 28 s with gamma_inertia 0.02).
//
// FiveTimesInertia...: the file's gains as shipped (thesis law (4.17), fixed gains) with a
// 5x jump, the largest they fly; there the mass adaptation is what separates the laws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "sim_test_support.hpp"
#include "tf/control/adaptive_geometric_controller.hpp"

namespace {

/// The file's adaptive / log-map parameters (w_n 40 rad/s) with scheduled attitude gains,
/// gamma_J 0.02 and the yaw axis at 10 rad/s.
tf::control::AdaptiveGeometricParams scheduled_params(tf::control::AdaptiveGeometricParams p) {
  constexpr double kFileBandwidthRadps = 40.0, kYawBandwidthRadps = 10.0;
  const double q = kYawBandwidthRadps / kFileBandwidthRadps;
  p.Kr_Nm_per_rad(2, 2) *= q * q;
  p.Kw_Nms_per_rad(2, 2) *= q;
  p.scale_attitude_gains_with_inertia_estimate = true;
  p.gamma_inertia = 0.02;
  return p;  // c of the file (half the wide-range (4.19) bound) passes the scheduled check
}

TEST(HelixAdaptation, ThesisJumpsAdaptiveWithScheduledGainsStaysBoundedLogMapDoesNot) {
  auto spec = tf::sim::test::load_shipped_scenario("thesis-4.6.3-helix");
  ASSERT_EQ(spec.plant.mass_schedule.size(), 2u);
  ASSERT_TRUE(spec.plant.mass_schedule[0].inertia_kgm2.has_value());
  const Eigen::Vector3d thesis_inertia(0.0030, 0.0037, 0.0051);
  ASSERT_LT((spec.plant.mass_schedule[0].inertia_kgm2->diagonal() - thesis_inertia).norm(), 1e-12);
  ASSERT_EQ(spec.plant.mass_schedule[1].mass_kg.value_or(0.0), 0.093);
  const auto file_make = spec.controllers.make;
  spec.controllers.make = [file_make](const std::string& name) -> std::unique_ptr<tf::control::Controller> {
    auto base = file_make(name);
    const auto* law = dynamic_cast<const tf::control::AdaptiveGeometricController*>(base.get());
    if (law == nullptr) return base;
    return std::make_unique<tf::control::AdaptiveGeometricController>(scheduled_params(law->params()));
  };
  spec.controllers.make_for_run = nullptr;  // ControllerRole then uses `make`

  const auto adaptive = tf::sim::run_embedded(spec, "adaptive", spec.seed);
  const auto logmap = tf::sim::run_embedded(spec, "logmap", spec.seed);
  ASSERT_TRUE(adaptive.metrics.finite);

  // Adaptive: we saw MAE 0.1 / 0.3 / 16.9 mm, max 0.30 m (z, after the mass jump).
  EXPECT_LT(adaptive.metrics.mae_m[0], 0.005);
  EXPECT_LT(adaptive.metrics.mae_m[1], 0.005);
  EXPECT_LT(adaptive.metrics.mae_m[2], 0.03);
  EXPECT_LT(adaptive.metrics.max_error_m, 0.5);
  EXPECT_LT(tf::sim::test::max_position_error_m(adaptive.rows, 35.0, 1e9), 0.05);
  // The roll/pitch estimates followed the jump (nominal 5.8e-5 / 7.2e-5; we saw 3.0e-3 /
  // 1.7e-3: the helix does not excite every direction, so J_bar_yy stays short of 3.7e-3).
  EXPECT_GT(adaptive.rows.back().inertia_estimate_diag_kgm2.x(), 0.5 * thesis_inertia.x());
  EXPECT_GT(adaptive.rows.back().inertia_estimate_diag_kgm2.y(), 0.25 * thesis_inertia.y());
  EXPECT_NEAR(adaptive.rows.back().mass_estimate_kg, 0.093, 0.005);

  // Log-map (same gains, J_bar = nominal J, no mass law): loses the helix after the
  // inertia jump (we saw MAE 1.4 / 1.7 / 1.7 m, max 7.9 m).
  const double logmap_mae_m = logmap.metrics.finite
                                  ? logmap.metrics.mae_m[0] + logmap.metrics.mae_m[1] + logmap.metrics.mae_m[2]
                                  : 1e9;
  EXPECT_GT(logmap_mae_m, 0.5);
  EXPECT_GT(logmap_mae_m, 20.0 * (adaptive.metrics.mae_m[0] + adaptive.metrics.mae_m[1] + adaptive.metrics.mae_m[2]));
}

TEST(HelixAdaptation, FiveTimesInertiaFileGainsAdaptiveTracksLogMapKeepsMassOffset) {
  auto spec = tf::sim::test::load_shipped_scenario("thesis-4.6.3-helix");
  ASSERT_EQ(spec.plant.mass_schedule.size(), 2u);
  ASSERT_TRUE(spec.plant.mass_schedule[0].inertia_kgm2.has_value());
  spec.plant.mass_schedule[0].inertia_kgm2 = 5.0 * spec.vehicle.inertia_kgm2;
  ASSERT_EQ(spec.plant.mass_schedule[1].mass_kg.value_or(0.0), 0.093);

  const auto adaptive = tf::sim::run_embedded(spec, "adaptive", spec.seed);
  const auto logmap = tf::sim::run_embedded(spec, "logmap", spec.seed);
  ASSERT_TRUE(adaptive.metrics.finite);
  ASSERT_TRUE(logmap.metrics.finite);

  // Adaptive: bounded, small error. We saw MAE 0.1/0.1/2.9 mm (max 0.14 m after the mass
  // jump) with the adaptation rates of libs/control as of 05:00, and z MAE 16 mm (max
  // 0.30 m) with the retuned gamma_mass of 05:14; the bounds leave room for tuning.
  for (int i = 0; i < 3; ++i) EXPECT_LT(adaptive.metrics.mae_m[static_cast<std::size_t>(i)], 0.03) << "axis " << i;
  EXPECT_LT(adaptive.metrics.max_error_m, 1.0);
  EXPECT_LT(tf::sim::test::max_position_error_m(adaptive.rows, 35.0, 1e9), 0.05);

  // Estimates inside the projection sets of the file (mass_bounds_kg [0.04, 0.12]:
  // centre 0.08, radius 0.04, epsilon 0.004; each diagonal entry of J_bar within the
  // ball around the midpoint of [J_ii / 2, inertia_max_diag_i], so |J_bar_ii| below
  // 1.44 x inertia_max_diag_i is a loose bound), and the mass estimate ends at
  // the true 0.093 kg.
  const Eigen::Vector3d inertia_max(0.0030, 0.0037, 0.0051);
  for (const auto& r : adaptive.rows) {
    ASSERT_GE(r.mass_estimate_kg, 0.036) << "t = " << r.time_s;
    ASSERT_LE(r.mass_estimate_kg, 0.124) << "t = " << r.time_s;
    for (int i = 0; i < 3; ++i) {
      ASSERT_LE(std::abs(r.inertia_estimate_diag_kgm2(i)), 1.44 * inertia_max(i)) << "t = " << r.time_s;
    }
  }
  EXPECT_NEAR(adaptive.rows.back().mass_estimate_kg, 0.093, 0.005);

  // Log-map: the 48 % mass error is a steady altitude offset (z MAE 0.23 m here), at
  // least 5x the adaptive law's, and it stays there to the end.
  EXPECT_GT(logmap.metrics.mae_m[2], 5.0 * adaptive.metrics.mae_m[2]);
  EXPECT_GT(logmap.metrics.mae_m[2], 0.1);
  EXPECT_GT(std::abs(logmap.rows.back().truth.position_ned_m.z() - logmap.rows.back().reference_position_ned_m.z()),
            0.3);
  EXPECT_EQ(logmap.rows.back().mass_estimate_kg, spec.vehicle.mass_kg);  // no adaptation
}

}  // namespace
