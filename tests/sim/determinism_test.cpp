// One scenario seed fixes a run bit for bit; another seed changes it when sensors add
// noise. A run that keeps no rows (KeepRows::kNone, trustfly sim without --out) has the
// same metrics to the bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sim_test_support.hpp"

namespace {

tf::sim::ScenarioSpec noisy_figure_eight() {
  auto spec = tf::sim::test::load_shipped_scenario("thesis-4.6.4-figure8");
  spec.duration_s = 12.0;  // 2 s of the figure-8
  // The thesis IMU (the file's `sensors: thesis_ch4_imu`) only adds biases to the state
  // the controllers see (its noise is on the accelerometer, which they do not use), so
  // the seed would not show; add position and gyro noise.
  EXPECT_TRUE(spec.sensors.has_value());
  spec.sensors->position_ned_m.noise_power_density = Eigen::Vector3d::Constant(1e-6);
  spec.sensors->angular_velocity_body_radps.noise_power_density = Eigen::Vector3d::Constant(1e-7);
  return spec;
}

TEST(Determinism, SameSeedSameRowsDifferentSeedDifferentRows) {
  const auto spec = noisy_figure_eight();
  const auto a = tf::sim::run_embedded(spec, "adaptive", 7);
  const auto b = tf::sim::run_embedded(spec, "adaptive", 7);
  std::string difference;
  EXPECT_TRUE(tf::sim::identical(a.rows, b.rows, &difference)) << difference;

  const auto c = tf::sim::run_embedded(spec, "adaptive", 8);
  EXPECT_FALSE(tf::sim::identical(a.rows, c.rows, nullptr));
  // Same reference and controller: the runs differ only by noise, so they stay close.
  EXPECT_NEAR(a.metrics.mae_m[0], c.metrics.mae_m[0], 0.05);
}

TEST(Determinism, ShippedFigureEightWithTheThesisImuIsRepeatable) {
  auto spec = tf::sim::test::load_shipped_scenario("thesis-4.6.4-figure8");
  spec.duration_s = 12.0;
  const auto a = tf::sim::run_embedded(spec, "logmap", spec.seed);
  const auto b = tf::sim::run_embedded(spec, "logmap", spec.seed);
  std::string difference;
  EXPECT_TRUE(tf::sim::identical(a.rows, b.rows, &difference)) << difference;
  // The gyro bias reaches the controller: measured and true rates differ by it.
  const auto& row = a.rows[100];
  EXPECT_NEAR(row.measured.angular_velocity_body_radps.x() - row.truth.angular_velocity_body_radps.x(), -0.0095,
              1e-12);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Determinism, KeepingNoRowsGivesTheSameMetricsBitForBit) {
  const auto spec = noisy_figure_eight();
  // esn as well: its label bookkeeping writes into the previous row when rows are kept.
  for (const char* controller : {"adaptive", "esn"}) {
    const auto kept = tf::sim::run_embedded(spec, controller, 7, nullptr, tf::sim::KeepRows::kAll);
    const auto none = tf::sim::run_embedded(spec, controller, 7, nullptr, tf::sim::KeepRows::kNone);
    EXPECT_EQ(kept.rows.size(), spec.step_count() + 1);
    EXPECT_TRUE(none.rows.empty());
    ASSERT_TRUE(kept.metrics.finite);
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(same_bits(kept.metrics.mae_m[i], none.metrics.mae_m[i])) << controller << " axis " << i;
      EXPECT_TRUE(same_bits(kept.metrics.rmse_m[i], none.metrics.rmse_m[i])) << controller << " axis " << i;
    }
    EXPECT_TRUE(same_bits(kept.metrics.max_error_m, none.metrics.max_error_m)) << controller;
    EXPECT_TRUE(same_bits(kept.metrics.final_error_m, none.metrics.final_error_m)) << controller;
    // And the same as the metrics computed afterwards from the kept rows.
    const auto from_rows = tf::sim::tracking_metrics(kept.rows);
    EXPECT_TRUE(same_bits(from_rows.mae_m[0], none.metrics.mae_m[0])) << controller;
  }
}

}  // namespace
