// Deterministic sources: values at given times against hand-evaluated expressions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "tf/disturbance/constant_wind.hpp"
#include "tf/disturbance/constant_wrench.hpp"
#include "tf/disturbance/gaussian_force.hpp"
#include "tf/disturbance/periodic_wind.hpp"
#include "tf/disturbance/sinusoidal_wrench.hpp"
#include "tf/disturbance/step_gust.hpp"
#include "tf/disturbance/thesis_scenarios.hpp"

namespace tf::disturbance {
namespace {

constexpr double kPi = std::numbers::pi;
const dynamics::RigidBodyState kState{};

TEST(GaussianForce, PulseDefinition515) {
  EXPECT_DOUBLE_EQ(gaussian_pulse(35.0, 3.0, 10.0, 3.0), 35.0);
  EXPECT_DOUBLE_EQ(gaussian_pulse(35.0, 3.0, 10.0, 13.0), 35.0 * std::exp(-0.5));
  EXPECT_DOUBLE_EQ(gaussian_pulse(20.0, 5.0, 5.0, -5.0), 20.0 * std::exp(-2.0));
}

TEST(GaussianForce, ThesisScenarioB516AtGivenTimes) {
  const GaussianForce source(thesis_scenario_b_force());
  for (double t : {0.0, 3.0, 5.0, 12.5, 28.0, 35.0, 50.0}) {
    const double fx = 35.0 * std::exp(-(t - 3.0) * (t - 3.0) / 200.0) +
                      20.0 * std::exp(-(t - 5.0) * (t - 5.0) / 50.0);
    const double fy = 20.0 * std::exp(-(t - 10.0) * (t - 10.0) / 50.0) +
                      30.0 * std::exp(-(t - 35.0) * (t - 35.0) / 32.0);
    const SourceOutput out = source.evaluate(t, kState);
    EXPECT_NEAR(out.force_ned_N.x(), fx, 1e-12) << "t " << t;
    EXPECT_NEAR(out.force_ned_N.y(), fy, 1e-12) << "t " << t;
    EXPECT_EQ(out.force_ned_N.z(), 0.0);
    EXPECT_EQ(out.torque_body_Nm.norm(), 0.0);
    EXPECT_EQ(out.wind_velocity_ned_mps.norm(), 0.0);
  }
  // The documented y choice: only during ~31-39 s does f_y exceed its 0-28 s maximum.
  double max_train = 0.0;
  for (double t = 0.0; t <= 28.0; t += 0.01) max_train = std::max(max_train, source.force_ned_N(t).y());
  for (double t = 28.0; t <= 50.0; t += 0.01) {
    const bool above = source.force_ned_N(t).y() > max_train;
    if (t < 31.0 || t > 39.0) {
      EXPECT_FALSE(above) << "t " << t;
    }
    if (t > 32.0 && t < 38.0) {
      EXPECT_TRUE(above) << "t " << t;
    }
  }
}

TEST(GaussianForce, ValidateRejectsNonPositiveSigma) {
  GaussianForceParams p;
  p.pulses_ned[2] = {{1.0, 0.0, 0.0}};
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pulses_ned[2][0].sigma_s"), std::string::npos);
  }
}

TEST(SinusoidalWrench, ThesisScenarioATorque) {
  const SinusoidalWrench torque(thesis_scenario_a_torque());
  const ConstantWrench force(thesis_scenario_a_force());
  for (double t : {0.0, 0.125, 0.25, 0.6, 1.0, 7.3, 19.99}) {
    const SourceOutput tau = torque.evaluate(t, kState);
    const double s = 2.0 * std::sin(2.0 * kPi * t);
    EXPECT_NEAR(tau.torque_body_Nm.x(), s, 1e-12);
    EXPECT_NEAR(tau.torque_body_Nm.y(), -s, 1e-12);
    EXPECT_EQ(tau.torque_body_Nm.z(), 0.0);
    EXPECT_EQ(tau.force_ned_N.norm(), 0.0);
    const SourceOutput f = force.evaluate(t, kState);
    EXPECT_EQ(f.force_ned_N, Eigen::Vector3d(5.0, 3.0, 0.0));
  }
  EXPECT_NEAR(torque.evaluate(0.25, kState).torque_body_Nm.x(), 2.0, 1e-15);
}

TEST(SinusoidalWrench, OffsetsPhasesAndPerAxisFrequencies) {
  SinusoidalWrenchParams p;
  p.force_ned_N.offset = Eigen::Vector3d(1.0, 2.0, 3.0);
  p.force_ned_N.amplitude = Eigen::Vector3d(0.5, 1.0, 2.0);
  p.force_ned_N.frequency_hz = Eigen::Vector3d(0.5, 2.0, 0.0);
  p.force_ned_N.phase_rad = Eigen::Vector3d(0.0, kPi / 2, kPi / 2);
  const SinusoidalWrench w(p);
  const double t = 0.3;
  const Eigen::Vector3d f = w.evaluate(t, kState).force_ned_N;
  EXPECT_NEAR(f.x(), 1.0 + 0.5 * std::sin(kPi * t), 1e-14);
  EXPECT_NEAR(f.y(), 2.0 + std::cos(4.0 * kPi * t), 1e-14);
  EXPECT_NEAR(f.z(), 5.0, 1e-14);
  p.torque_body_Nm.frequency_hz.y() = -1.0;
  EXPECT_THROW(SinusoidalWrench{p}, std::invalid_argument);
}

TEST(PeriodicWind, Fig36Profile) {
  const PeriodicWind wind(thesis_periodic_wind_fig_3_6());
  // 2.5 sin(pi t / 5) + 2.5: mean at t = 0, 5 m/s at 2.5 s, 0 at 7.5 s, period 10 s.
  EXPECT_NEAR(wind.speed_mps(0.0), 2.5, 1e-14);
  EXPECT_NEAR(wind.speed_mps(2.5), 5.0, 1e-14);
  EXPECT_NEAR(wind.speed_mps(7.5), 0.0, 1e-14);
  for (double t : {0.3, 1.7, 4.2, 11.1, 33.3}) {
    const Eigen::Vector3d v = wind.evaluate(t, kState).wind_velocity_ned_mps;
    EXPECT_NEAR(v.x(), 2.5 * std::sin(kPi * t / 5.0) + 2.5, 1e-13);
    EXPECT_EQ(v.y(), 0.0);
    EXPECT_EQ(v.z(), 0.0);
    EXPECT_NEAR(wind.speed_mps(t + 10.0), wind.speed_mps(t), 1e-12);
  }
}

TEST(PeriodicWind, DirectionIsNormalised) {
  PeriodicWindParams p;
  p.direction_ned = Eigen::Vector3d(0.0, 3.0, 4.0);
  p.amplitude_mps = 0.0;
  p.mean_speed_mps = 10.0;
  const PeriodicWind wind(p);
  EXPECT_LT((wind.evaluate(1.0, kState).wind_velocity_ned_mps - Eigen::Vector3d(0, 6, 8)).norm(),
            1e-14);
  p.direction_ned.setZero();
  EXPECT_THROW(PeriodicWind{p}, std::invalid_argument);
}

TEST(StepGust, EnvelopeShape) {
  StepGustParams p;
  p.gust_ned_mps = Eigen::Vector3d(0.0, 4.0, 0.0);
  p.start_time_s = 2.0;
  p.ramp_time_s = 1.0;
  p.hold_time_s = 3.0;
  const StepGust gust(p);
  EXPECT_EQ(gust.envelope(1.99), 0.0);
  EXPECT_NEAR(gust.envelope(2.5), 0.5, 1e-15);                          // half-way up
  EXPECT_NEAR(gust.envelope(2.25), 0.5 * (1.0 - std::cos(kPi / 4)), 1e-15);
  EXPECT_EQ(gust.envelope(3.0), 1.0);
  EXPECT_EQ(gust.envelope(5.9), 1.0);
  EXPECT_NEAR(gust.envelope(6.5), 0.5, 1e-15);                          // half-way down
  EXPECT_EQ(gust.envelope(7.0), 0.0);
  EXPECT_EQ(gust.envelope(100.0), 0.0);
  EXPECT_NEAR(gust.evaluate(2.5, kState).wind_velocity_ned_mps.y(), 2.0, 1e-15);

  p.ramp_time_s = 0.0;
  p.hold_time_s = std::numeric_limits<double>::infinity();
  const StepGust step(p);
  EXPECT_EQ(step.envelope(1.999), 0.0);
  EXPECT_EQ(step.envelope(2.0), 1.0);
  EXPECT_EQ(step.envelope(1e9), 1.0);
  p.ramp_time_s = -1.0;
  EXPECT_THROW(StepGust{p}, std::invalid_argument);
}

TEST(ConstantWind, ReportsAirVelocityOnly) {
  ConstantWindParams p;
  p.wind_ned_mps = Eigen::Vector3d(1.0, -2.0, 0.5);
  const ConstantWind wind(p);
  const SourceOutput out = wind.evaluate(12.0, kState);
  EXPECT_EQ(out.wind_velocity_ned_mps, p.wind_ned_mps);
  EXPECT_EQ(out.force_ned_N.norm(), 0.0);
  p.wind_ned_mps.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ConstantWind{p}, std::invalid_argument);
}

}  // namespace
}  // namespace tf::disturbance
