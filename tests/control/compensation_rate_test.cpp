// NominalGeometricParams::feed_forward_compensation_rate: w_ref (5.8d) gets the rate of
// the force compensation, since R_ref follows -f_u = -(f_bar - f_a_hat) (5.10). Checked
// against the closed-form angular velocity of a thrust axis that tilts about body y.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tf/control/nominal_geometric_controller.hpp"
#include "closed_loop.hpp"

namespace tf::control {
namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kDt = 0.02;
constexpr double kMass = 2.95;
constexpr double kG = 9.81;
constexpr double kRateNps = 2.0;  // compensation ramp along north, N/s

// Hover exactly at the reference (no feedback terms, zero jerk), so f_u = -m g e3 - c
// with c = [r k dt, 0, 0]: z_d = [c, 0, m g] / |.|, a rotation theta = atan(c / (m g))
// about y, whose rate is theta' = c' m g / ((m g)^2 + c^2).
double tilt_rate_radps(double c_N, double c_rate_Nps) {
  const double mg = kMass * kG;
  return c_rate_Nps * mg / (mg * mg + c_N * c_N);
}

struct RampRun {
  NominalGeometricController controller;
  trajectory::ReferencePoint ref;
  dynamics::RigidBodyState state;
  explicit RampRun(const NominalGeometricParams& p) : controller(p) {
    ref.position_ned_m = Vec3(0.0, 0.0, -5.0);
    state = testing::hover_state(ref.position_ned_m);
  }
  // Update k with the compensation of the ramp at step k; returns w_ref (in D).
  Vec3 step(int k) {
    DisturbanceCompensation c;
    c.force_ned_N = Vec3(kRateNps * k * kDt, 0.0, 0.0);
    controller.set_compensation(c);
    controller.update(state, ref, kDt);
    return controller.status().angular_velocity_desired_radps;
  }
};

NominalGeometricParams params_with(bool feed_forward, double filter_s) {
  NominalGeometricParams p = NominalGeometricParams::thesis_ch5();
  p.feed_forward_compensation_rate = feed_forward;
  p.compensation_rate_filter_s = filter_s;
  return p;
}

TEST(CompensationRateFeedForward, OffByDefaultLeavesTheReferenceRateOnly) {
  EXPECT_FALSE(NominalGeometricParams::thesis_ch5().feed_forward_compensation_rate);
  RampRun run(params_with(false, 0.0));
  for (int k = 0; k < 5; ++k) EXPECT_LT(run.step(k).norm(), 1e-15) << "step " << k;
}

TEST(CompensationRateFeedForward, UnfilteredRateIsTheTiltRateOfTheThrustAxis) {
  RampRun run(params_with(true, 0.0));
  EXPECT_LT(run.step(0).norm(), 1e-15);  // no previous compensation: no rate yet
  for (int k = 1; k < 6; ++k) {
    const Vec3 w = run.step(k);
    const double c = kRateNps * k * kDt;
    EXPECT_NEAR(w.y(), tilt_rate_radps(c, kRateNps), 1e-12) << "step " << k;
    EXPECT_NEAR(w.x(), 0.0, 1e-12);
    EXPECT_NEAR(w.z(), 0.0, 1e-12);
  }
  // reset() forgets the previous compensation: the next update has no rate again.
  run.controller.reset();
  EXPECT_LT(run.step(7).norm(), 1e-15);
}

TEST(CompensationRateFeedForward, FilteredRateFollowsTheFirstOrderStepResponse) {
  const double tau = 0.1;
  const double a = kDt / (tau + kDt);
  RampRun run(params_with(true, tau));
  run.step(0);
  for (int k = 1; k < 40; ++k) {
    const Vec3 w = run.step(k);
    // The filter sees the constant rate r from update 1 on: r (1 - (1 - a)^k).
    const double filtered = kRateNps * (1.0 - std::pow(1.0 - a, k));
    EXPECT_NEAR(w.y(), tilt_rate_radps(kRateNps * k * kDt, filtered), 1e-12) << "step " << k;
  }
}

TEST(CompensationRateFeedForward, ValidateNamesTheFilterField) {
  try {
    NominalGeometricController c(params_with(true, -0.1));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("compensation_rate_filter_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tf::control
