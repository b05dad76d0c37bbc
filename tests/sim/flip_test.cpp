// Thesis 4.6.2: the 360 degree flip (configs/scenarios/thesis-4.6.2-flip.yaml). The
// drone must really turn over (attitude-only tracking of R_d = exp(4 pi t hat(e_y))),
// track that rotation closely, stop it, and hold its position before and after.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim_test_support.hpp"
#include "tf/math/so3.hpp"

namespace {

using tf::sim::test::max_attitude_error_rad;
using tf::sim::test::max_position_error_m;

class FlipTest : public ::testing::TestWithParam<const char*> {};

TEST_P(FlipTest, TurnsOverTracksTheTurnAndRecovers) {
  const auto spec = tf::sim::test::load_shipped_scenario("thesis-4.6.2-flip");
  const auto run = tf::sim::run_embedded(spec, GetParam(), spec.seed);
  ASSERT_TRUE(run.metrics.finite);
  const auto& rows = run.rows;

  // Hover before the flip (the run starts in hover at the reference point).
  EXPECT_LT(max_position_error_m(rows, 0.0, 15.0), 0.1);
  EXPECT_LT(max_attitude_error_rad(rows, 0.0, 15.0), 1e-3);

  // During the flip (15 s .. 15.5 s) the body passes through upside down: its rotation
  // from the hover attitude (I) reaches nearly pi; it tracks R_d(t) within 0.6 rad
  // (the largest errors are right after the steps of w_d at both ends).
  double max_turn_rad = 0.0;
  double pitch_rate_sum_radps = 0.0;
  int flip_rows = 0;
  for (const auto& r : rows) {
    if (r.time_s < 15.0 || r.time_s >= 15.5) continue;
    max_turn_rad = std::max(max_turn_rad, tf::math::rotation_angle_between(r.truth.R_ned_from_body,
                                                                            Eigen::Matrix3d::Identity()));
    pitch_rate_sum_radps += r.truth.angular_velocity_body_radps.y();
    ++flip_rows;
  }
  EXPECT_GT(max_turn_rad, 3.0);
  // Mean body rate about e_y close to the commanded 4 pi rad/s (one turn in 0.5 s).
  EXPECT_NEAR(pitch_rate_sum_radps / flip_rows, 4.0 * std::numbers::pi, 1.5);
  EXPECT_LT(max_attitude_error_rad(rows, 15.0, 15.5), 0.6);

  // The rotation is stopped and the attitude recovers within ~1 s of the flip's end
  // (we see < 0.05 rad from 16.45 s on), the position within ~4 s (< 0.1 m from 19.5 s).
  EXPECT_LT(max_attitude_error_rad(rows, 16.5, 1e9), 0.05);
  EXPECT_LT(max_position_error_m(rows, 20.0, 1e9), 0.1);
  // It never comes near the ground (hover at 6 m altitude, ~3.4 m lost).
  for (const auto& r : rows) ASSERT_LT(r.truth.position_ned_m.z(), -2.0) << "t = " << r.time_s;
}

INSTANTIATE_TEST_SUITE_P(Controllers, FlipTest, ::testing::Values("adaptive", "logmap", "nominal"));

}  // namespace
