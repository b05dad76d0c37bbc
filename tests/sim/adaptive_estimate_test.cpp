// The robust adaptive law on what a real vehicle measures (issue #20): the controllers
// fly on the onboard error-state Kalman filter (state_source: estimated: ICM-42688-class
// IMU, motion capture, magnetometer) through the thesis's m and J changes (J to
// diag(0.0030, 0.0037, 0.0051) kg m^2, ~51x nominal, and m to 0.093 kg 10 s later), with
// the shipped scenario files:
//   thesis-4.6.3-helix-sensors      jumps at 10 / 20 s (the helix's start, as 4.6.3)
//   thesis-4.6.4-figure8-sensors    jumps at 25 / 35 s, in the steady figure-8 (the file
//                                   says why not at the unblended 10 s start)
// Bounded means: no crash, a finite run and the position error below a stated bound for
// the whole run, on each of seeds 1..6 (each seed draws other sensor noise, biases and
// filter start errors). Both files identify the inertia from torque
// (identify_inertia_from_torque, libs/control README); with the error-driven (4.18)
// extension instead, 4 of 6 helix seeds and every figure-8 seed crashed
// (docs/estimation.md). The log-map law (no adaptation) is checked to crash after the
// inertia jump, so the bound is the adaptation's doing.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "sim_test_support.hpp"

namespace {

constexpr std::uint64_t kSeeds = 6;

struct Bound {
  double whole_run_m;       ///< max position error over the whole run
  double after_jumps_m;     ///< max position error from the inertia jump to the end
};

void expect_bounded_on_every_seed(const std::string& scenario, const Bound& bound) {
  const auto spec = tf::sim::test::load_shipped_scenario(scenario);
  ASSERT_EQ(spec.plant.mass_schedule.size(), 2u);
  ASSERT_TRUE(spec.plant.mass_schedule[0].inertia_kgm2.has_value());
  const Eigen::Vector3d thesis_inertia(0.0030, 0.0037, 0.0051);
  ASSERT_LT((spec.plant.mass_schedule[0].inertia_kgm2->diagonal() - thesis_inertia).norm(), 1e-12);
  ASSERT_EQ(spec.plant.mass_schedule[1].mass_kg.value_or(0.0), 0.093);
  const double inertia_jump_s = spec.plant.mass_schedule[0].time_s;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const auto run = tf::sim::run_embedded(spec, "adaptive", seed);
    EXPECT_FALSE(run.crash.has_value()) << scenario << " seed " << seed << " crashed at t = "
                                        << (run.crash ? run.crash->time_s : 0.0) << " s";
    ASSERT_TRUE(run.metrics.finite) << scenario << " seed " << seed;
    EXPECT_LT(run.metrics.max_error_m, bound.whole_run_m) << scenario << " seed " << seed;
    EXPECT_LT(tf::sim::test::max_position_error_m(run.rows, inertia_jump_s, 1e9), bound.after_jumps_m)
        << scenario << " seed " << seed;
    // The estimate followed the jump on the roll and pitch axes (the ones the flights excite).
    const Eigen::Vector3d J_end = run.rows.back().inertia_estimate_diag_kgm2;
    EXPECT_GT(J_end.x(), 0.5 * thesis_inertia.x()) << scenario << " seed " << seed;
    EXPECT_GT(J_end.y(), 0.5 * thesis_inertia.y()) << scenario << " seed " << seed;
  }
  const auto logmap = tf::sim::run_embedded(spec, "logmap", 1, nullptr, tf::sim::KeepRows::kNone);
  ASSERT_TRUE(logmap.crash.has_value()) << scenario << ": log-map expected to lose the vehicle after the jump";
  EXPECT_GT(logmap.crash->time_s, inertia_jump_s);
}

// Largest error 0.30 m: the altitude after the 48 % mass jump, as on the true state.
TEST(AdaptiveOnEstimate, HelixWithThesisJumpsBoundedOnSixSeeds) {
  expect_bounded_on_every_seed("thesis-4.6.3-helix-sensors", Bound{0.5, 0.5});
}

// Largest error 1.43 m: the first second of the unblended 5.6 m/s reference step at 10 s
// (the nominal vehicle; the true-state file without jumps has 1.44 m); after the jumps
// the error stays below 0.31 m (the mass jump).
TEST(AdaptiveOnEstimate, Figure8WithThesisJumpsBoundedOnSixSeeds) {
  expect_bounded_on_every_seed("thesis-4.6.4-figure8-sensors", Bound{2.0, 0.5});
}

}  // namespace
