// Sensor model: bias, noise statistics (std = sqrt(P / Ts)), determinism.
#include "tf/dynamics/sensors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tf/math/so3.hpp"

namespace tf::dynamics {
namespace {

constexpr double kTs = 0.005;

TEST(Sensors, NoisePowerToStdMapping) {
  // Thesis accel x: P = 0.2183e-3 (m/s^2)^2/Hz at 200 Hz -> sqrt(0.04366) m/s^2.
  EXPECT_NEAR(noise_std_from_power_density(0.2183e-3, kTs), std::sqrt(0.2183e-3 / kTs), 1e-15);
  EXPECT_NEAR(noise_std_from_power_density(0.2183e-3, kTs), 0.208950, 1e-6);
  const SensorModel model(SensorParams::thesis_ch4_imu(kTs), 1);
  EXPECT_NEAR(model.specific_force_noise_std_mps2().z(), std::sqrt(0.3725e-3 / kTs), 1e-15);
}

TEST(Sensors, ThesisImuStatisticsMatchBiasAndStd) {
  const SensorParams params = SensorParams::thesis_ch4_imu(kTs);
  SensorModel model(params, 12345);
  RigidBodyState truth;
  truth.angular_velocity_body_radps = Eigen::Vector3d(0.1, -0.2, 0.3);
  const Eigen::Vector3d true_f(0.0, 0.0, -9.8);
  const int n = 200000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero();
  double cross = 0.0;
  for (int k = 0; k < n; ++k) {
    const SensorMeasurement m = model.measure(truth, true_f);
    const Eigen::Vector3d e = m.specific_force_body_mps2 - true_f;
    sum += e;
    sum_sq += e.cwiseProduct(e);
    cross += (e.x() - params.specific_force_body_mps2.bias.x()) *
             (e.y() - params.specific_force_body_mps2.bias.y());
    // Gyro: bias only (noise power 0 in the thesis); position etc. exact.
    ASSERT_EQ(m.state.angular_velocity_body_radps,
              truth.angular_velocity_body_radps + params.angular_velocity_body_radps.bias);
    ASSERT_EQ(m.state.position_ned_m, truth.position_ned_m);
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d var = sum_sq / n - mean.cwiseProduct(mean);
  const Eigen::Vector3d expected_std =
      (params.specific_force_body_mps2.noise_power_density / kTs).cwiseSqrt();
  for (int i = 0; i < 3; ++i) {
    // Mean within 5 standard errors; std within 1 % (its standard error is 0.16 %).
    EXPECT_NEAR(mean(i), params.specific_force_body_mps2.bias(i), 5.0 * expected_std(i) / std::sqrt(n))
        << "axis " << i;
    EXPECT_NEAR(std::sqrt(var(i)) / expected_std(i), 1.0, 0.01) << "axis " << i;
  }
  // Axes are independent: correlation coefficient ~ 0 (5 standard errors of 1/sqrt(n)).
  EXPECT_LT(std::abs(cross / n / (expected_std.x() * expected_std.y())), 5.0 / std::sqrt(n));
}

TEST(Sensors, SameSeedSameSamplesDifferentSeedDifferentSamples) {
  SensorParams p = SensorParams::thesis_ch4_imu(kTs);
  p.position_ned_m.noise_power_density = Eigen::Vector3d::Constant(1e-4);
  SensorModel a(p, 99), b(p, 99), c(p, 100);
  RigidBodyState truth;
  bool any_difference = false;
  for (int k = 0; k < 100; ++k) {
    const SensorMeasurement ma = a.measure(truth, Eigen::Vector3d::Zero());
    const SensorMeasurement mb = b.measure(truth, Eigen::Vector3d::Zero());
    const SensorMeasurement mc = c.measure(truth, Eigen::Vector3d::Zero());
    ASSERT_EQ(ma.state.position_ned_m, mb.state.position_ned_m);
    ASSERT_EQ(ma.specific_force_body_mps2, mb.specific_force_body_mps2);
    any_difference = any_difference || ma.state.position_ned_m != mc.state.position_ned_m;
  }
  EXPECT_TRUE(any_difference);
}

TEST(Sensors, GaussianSamplerIsReproducibleAndStandard) {
  GaussianSampler g1(2024), g2(2024);
  double sum = 0.0, sum_sq = 0.0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const double x = g1.next();
    ASSERT_EQ(x, g2.next());
    sum += x;
    sum_sq += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum_sq / n, 1.0, 0.02);
}

TEST(Sensors, AttitudeErrorIsABodyFrameRotationVector) {
  SensorParams p;
  p.sample_time_s = kTs;
  p.attitude_body_rad.bias = Eigen::Vector3d(0.01, -0.02, 0.03);
  SensorModel model(p, 5);
  RigidBodyState truth;
  truth.R_ned_from_body = tf::math::rotation_from_euler_zyx(Eigen::Vector3d(0.3, 0.2, 1.0));
  const SensorMeasurement m = model.measure(truth, Eigen::Vector3d::Zero());
  const Eigen::Vector3d error =
      tf::math::so3_log(truth.R_ned_from_body.transpose() * m.state.R_ned_from_body);
  EXPECT_LT((error - p.attitude_body_rad.bias).norm(), 1e-14);
}

TEST(Sensors, InvalidParamsAreNamed) {
  SensorParams p;
  p.velocity_ned_mps.noise_power_density.y() = -1.0;
  try {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("velocity_ned_mps.noise_power_density[1]", 0), 0u) << e.what();
  }
  p = SensorParams{};
  p.sample_time_s = 0.0;
  EXPECT_THROW(SensorModel(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace tf::dynamics
