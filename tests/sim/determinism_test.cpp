// One scenario seed fixes a run bit for bit; another seed changes it when sensors add
// noise.
#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
