// SensorSuite: the per-sample statistics implied by the datasheet units, the bias random
// walk, fix latency and dropouts, validation messages and seeded determinism.
#include "tf/sensors/sensor_suite.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace tf::sensors {
namespace {

const Eigen::Vector3d kHoverForce(0.0, 0.0, -9.81);

TEST(SensorSuite, ImuWhiteNoiseStdIsDensityTimesSqrtRate) {
  SensorSuiteParams p = outdoor_rtk_suite();
  p.imu.gyro_bias_random_walk_radps_per_sqrt_s = 0.0;
  p.imu.accel_bias_random_walk_mps2_per_sqrt_s = 0.0;
  SensorSuite suite(p, 7);
  const Eigen::Vector3d gyro_bias = suite.gyro_bias_radps();
  const Eigen::Vector3d accel_bias = suite.accel_bias_mps2();
  dynamics::RigidBodyState truth;
  const int n = 100000;
  Eigen::Vector3d sg = Eigen::Vector3d::Zero(), sa = Eigen::Vector3d::Zero();
  Eigen::Vector3d mg = Eigen::Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    suite.sample(static_cast<std::uint64_t>(k), truth, kHoverForce);
    const Eigen::Vector3d eg = suite.imu().angular_velocity_body_radps - gyro_bias;
    const Eigen::Vector3d ea = suite.imu().specific_force_body_mps2 - kHoverForce - accel_bias;
    sg += eg.cwiseProduct(eg);
    sa += ea.cwiseProduct(ea);
    mg += eg;
  }
  const double gyro_std = p.imu.gyro_noise_density_radps_per_sqrt_hz * std::sqrt(1000.0);
  const double accel_std = p.imu.accel_noise_density_mps2_per_sqrt_hz * std::sqrt(1000.0);
  // 1e5 samples: the sample std is within 1 % (7 sigma of its own 0.22 % spread).
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::sqrt(sg(i) / n), gyro_std, 0.01 * gyro_std) << i;
    EXPECT_NEAR(std::sqrt(sa(i) / n), accel_std, 0.01 * accel_std) << i;
    EXPECT_NEAR(mg(i) / n, 0.0, 5.0 * gyro_std / std::sqrt(n)) << i;
  }
  // ICM-42688 datasheet figures as SI.
  EXPECT_NEAR(p.imu.gyro_noise_density_radps_per_sqrt_hz, 0.0028 * M_PI / 180.0, 1e-15);
  EXPECT_NEAR(p.imu.accel_noise_density_mps2_per_sqrt_hz, 70e-6 * 9.80665, 1e-15);
}

TEST(SensorSuite, BiasRandomWalkVarianceGrowsLinearlyInTime) {
  SensorSuiteParams p = outdoor_rtk_suite();
  p.imu.gyro_turn_on_bias_std_radps = 0.0;
  const int runs = 400;
  const int ticks = 1000;  // 1 s at 1 kHz
  double sum_sq = 0.0;
  dynamics::RigidBodyState truth;
  for (int r = 0; r < runs; ++r) {
    SensorSuite suite(p, 1000 + static_cast<std::uint64_t>(r));
    for (int k = 0; k < ticks; ++k) suite.sample(static_cast<std::uint64_t>(k), truth, kHoverForce);
    sum_sq += suite.gyro_bias_radps().squaredNorm() / 3.0;
  }
  const double expected = std::pow(p.imu.gyro_bias_random_walk_radps_per_sqrt_s, 2) * 1.0;
  // 1200 chi-square(1) samples: the mean is within 4 sigma = 4 sqrt(2/1200) = 16 %.
  EXPECT_NEAR(sum_sq / runs, expected, 0.17 * expected);
}

TEST(SensorSuite, FixesArriveOneLatencyAfterTheirSampleAndNotInDropouts) {
  SensorSuiteParams p = outdoor_rtk_suite();
  p.position.dropouts = {{2.0, 3.0}};
  SensorSuite suite(p, 3);
  dynamics::RigidBodyState truth;
  truth.position_ned_m = Eigen::Vector3d(1, 2, -3);
  int positions = 0, heights = 0, yaws = 0;
  for (std::uint64_t k = 0; k < 5000; ++k) {
    suite.sample(k, truth, kHoverForce);
    for (const auto& z : suite.delivered()) {
      if (z.kind == AidingKind::kPositionNed) {
        ++positions;
        EXPECT_EQ(k - z.sample_tick, 50u);  // 50 ms at 1 kHz
        EXPECT_EQ(z.sample_tick % 100, 0u);  // 10 Hz
        const double t = static_cast<double>(z.sample_tick) * 1e-3;
        EXPECT_FALSE(t >= 2.0 && t < 3.0) << t;
      }
      if (z.kind == AidingKind::kHeightUp) {
        ++heights;
        EXPECT_EQ(k, z.sample_tick);
      }
      if (z.kind == AidingKind::kYaw) ++yaws;
    }
  }
  EXPECT_EQ(positions, 50 - 10);  // sampled at 0.0..4.9 s (the last arrives at 4.95 s), minus 2.0..2.9 s
  EXPECT_EQ(heights, 250);
  EXPECT_EQ(yaws, 250);
}

TEST(SensorSuite, SameSeedSameSamplesAndOtherSensorsDoNotShiftTheImuStream) {
  SensorSuiteParams with_all = outdoor_rtk_suite();
  SensorSuiteParams imu_only = with_all;
  imu_only.has_position = imu_only.has_barometer = imu_only.has_yaw = false;
  SensorSuite a(with_all, 11), b(with_all, 11), c(imu_only, 11);
  dynamics::RigidBodyState truth;
  for (std::uint64_t k = 0; k < 300; ++k) {
    a.sample(k, truth, kHoverForce);
    b.sample(k, truth, kHoverForce);
    c.sample(k, truth, kHoverForce);
    ASSERT_EQ(a.imu().specific_force_body_mps2, b.imu().specific_force_body_mps2);
    ASSERT_EQ(a.imu().angular_velocity_body_radps, c.imu().angular_velocity_body_radps);
  }
}

TEST(SensorSuite, ValidationNamesTheField) {
  SensorSuiteParams p = outdoor_rtk_suite();
  p.position.rate_hz = 7.0;  // 1000 / 7 is not an integer
  try {
    p.validate();
    FAIL() << "expected a rejection";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("position.rate_hz"), std::string::npos) << e.what();
  }
  p = outdoor_rtk_suite();
  p.position.position_noise_std_m.y() = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = outdoor_rtk_suite();
  p.imu.gyro_noise_density_radps_per_sqrt_hz = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_THROW(imu_preset("bmi088"), std::invalid_argument);
}

TEST(SensorSuite, RefusesSkippedTicks) {
  SensorSuite suite(outdoor_rtk_suite(), 1);
  dynamics::RigidBodyState truth;
  suite.sample(0, truth, kHoverForce);
  EXPECT_THROW(suite.sample(2, truth, kHoverForce), std::invalid_argument);
}

}  // namespace
}  // namespace tf::sensors
