// Thesis 4.6.3: the elliptical helix with a jump of the inertia (10 s, 51x nominal:
// diag(0.0030, 0.0037, 0.0051) kg m^2) and of the mass (20 s to 0.093 kg).
//
// ThesisJumps...: the thesis claim, with the scenario file as shipped. The adaptive law
// keeps the error bounded (mm) while the log-map law without adaptation ([95]) loses the
// attitude loop after the jump. This needs the deviation the file turns on,
// scale_attitude_gains_with_inertia_estimate (K_r, K_w scheduled with J_bar, (4.18)
// extended by the matching regressor; libs/control README): with fixed K_r, K_w sized
// for the nominal J the loop keeps w_n / sqrt(51) and zeta / sqrt(51) after the jump and
// every law diverges. The file's gamma_inertia 0.02 and 10 rad/s yaw loop are why
// (libs/control README, "Scheduled attitude gains").
//
// FiveTimesInertia...: the file's settings with a 5x jump instead; there the mass
// adaptation is what separates the laws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sim_test_support.hpp"

namespace {

TEST(HelixAdaptation, ThesisJumpsAdaptiveWithScheduledGainsStaysBoundedLogMapDoesNot) {
  auto spec = tf::sim::test::load_shipped_scenario("thesis-4.6.3-helix");
  ASSERT_EQ(spec.plant.mass_schedule.size(), 2u);
  ASSERT_TRUE(spec.plant.mass_schedule[0].inertia_kgm2.has_value());
  const Eigen::Vector3d thesis_inertia(0.0030, 0.0037, 0.0051);
  ASSERT_LT((spec.plant.mass_schedule[0].inertia_kgm2->diagonal() - thesis_inertia).norm(), 1e-12);
  ASSERT_EQ(spec.plant.mass_schedule[1].mass_kg.value_or(0.0), 0.093);

  const auto adaptive = tf::sim::run_embedded(spec, "adaptive", spec.seed);
  const auto logmap = tf::sim::run_embedded(spec, "logmap", spec.seed);
  ASSERT_TRUE(adaptive.metrics.finite);

  // Adaptive: mm-level MAE; the largest error is in z, after the mass jump.
  EXPECT_LT(adaptive.metrics.mae_m[0], 0.005);
  EXPECT_LT(adaptive.metrics.mae_m[1], 0.005);
  EXPECT_LT(adaptive.metrics.mae_m[2], 0.03);
  EXPECT_LT(adaptive.metrics.max_error_m, 0.5);
  EXPECT_LT(tf::sim::test::max_position_error_m(adaptive.rows, 35.0, 1e9), 0.05);
  // The roll/pitch estimates followed the jump from the nominal 5.8e-5 / 7.2e-5 (the helix
  // does not excite every direction, so J_bar_yy stays short of 3.7e-3).
  EXPECT_GT(adaptive.rows.back().inertia_estimate_diag_kgm2.x(), 0.5 * thesis_inertia.x());
  EXPECT_GT(adaptive.rows.back().inertia_estimate_diag_kgm2.y(), 0.25 * thesis_inertia.y());
  EXPECT_NEAR(adaptive.rows.back().mass_estimate_kg, 0.093, 0.005);

  // Log-map (same gains, J_bar = nominal J, no mass law): loses the helix after the
  // inertia jump (MAE of metres).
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

  // Adaptive: bounded, small error; the bounds leave room for tuning the adaptation rates.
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

  // Log-map: the 48 % mass error is a steady altitude offset, at least 5x the adaptive
  // law's, and it stays there to the end.
  EXPECT_GT(logmap.metrics.mae_m[2], 5.0 * adaptive.metrics.mae_m[2]);
  EXPECT_GT(logmap.metrics.mae_m[2], 0.1);
  EXPECT_GT(std::abs(logmap.rows.back().truth.position_ned_m.z() - logmap.rows.back().reference_position_ned_m.z()),
            0.3);
  EXPECT_EQ(logmap.rows.back().mass_estimate_kg, spec.vehicle.mass_kg);  // no adaptation
}

}  // namespace
