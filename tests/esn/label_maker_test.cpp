// Labels (5.5) on a synthetic flight whose accelerations are constant over each sample
// interval, so the finite differences recover the applied disturbance to rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "synthetic_flight.hpp"
#include "tf/esn/label_maker.hpp"

namespace tf::esn {
namespace {

TEST(LabelMaker, RecoversAKnownConstantDisturbanceExactly) {
  // Anisotropic inertia so the gyroscopic term w^ J w matters, and a tilted, turning
  // flight (the figure-8) so R f_u has all components.
  NominalModel model = test::thesis_vehicle();
  model.inertia_kgm2 = Eigen::Vector3d(0.3, 0.5, 0.7).asDiagonal();
  test::KnownDisturbance d;
  d.force_constant_ned_N = Eigen::Vector3d(5.0, 3.0, -1.5);
  d.torque_constant_body_Nm = Eigen::Vector3d(0.4, -0.2, 0.1);
  const test::FlightLog log = test::fly_figure_eight(model, d, 500);

  LabelMaker labels(model);
  double max_rate = 0.0;
  for (std::size_t k = 0; k < log.states.size(); ++k) {
    const AppliedWrench applied = k == 0 ? AppliedWrench{} : log.wrenches[k - 1];
    const LabelResult r = labels.push(log.states[k], applied);
    if (k == 0) {
      EXPECT_FALSE(r.valid);
      continue;
    }
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.step, k - 1);
    const Wrench6& truth = log.disturbances[k - 1];
    EXPECT_LE((r.label.head<3>() - truth.head<3>()).norm(), 1e-9 * (1.0 + truth.head<3>().norm())) << k;
    EXPECT_LE((r.label.tail<3>() - truth.tail<3>()).norm(), 1e-9 * (1.0 + truth.tail<3>().norm())) << k;
    max_rate = std::max(max_rate, log.states[k].angular_velocity_body_radps.norm());
  }
  EXPECT_GT(max_rate, 0.05);  // the gyroscopic term was exercised
}

TEST(LabelMaker, GyroscopicTermUsesTheEarlierAngularVelocity) {
  // Torque-free spin of an asymmetric body over one explicit-Euler step (5.5b): the
  // label is zero only with w[k-1]^ J w[k-1], not with w[k].
  NominalModel model;
  model.inertia_kgm2 = Eigen::Vector3d(0.2, 0.5, 0.9).asDiagonal();
  const double ts = model.sample_time_s;
  StateSample a;
  a.step = 7;
  a.angular_velocity_body_radps = Eigen::Vector3d(3.0, -2.0, 1.0);
  const Eigen::Vector3d& w = a.angular_velocity_body_radps;
  StateSample b = a;
  b.step = 8;
  b.angular_velocity_body_radps = w + ts * model.inertia_kgm2.inverse() * (-w.cross(model.inertia_kgm2 * w));
  AppliedWrench hover;
  hover.thrust_N = model.mass_kg * model.gravity_mps2;
  const Wrench6 label = make_label(model, a, b, hover);
  EXPECT_LE(label.norm(), 1e-12);
}

TEST(LabelMaker, ThrustSignConvention) {
  // Level vehicle at rest, T = m g along body -z (up): no disturbance.
  NominalModel model;
  model.mass_kg = 2.0;
  StateSample a;
  StateSample b;
  b.step = 1;
  AppliedWrench w;
  w.thrust_N = 2.0 * model.gravity_mps2;
  EXPECT_LE(make_label(model, a, b, w).norm(), 1e-12);
  // Same samples without thrust: something else must have held the vehicle up: an
  // upward (-z in NED) force of m g.
  w.thrust_N = 0.0;
  const Wrench6 label = make_label(model, a, b, w);
  EXPECT_NEAR(label(2), -2.0 * model.gravity_mps2, 1e-12);
  EXPECT_NEAR(label.head<2>().norm() + label.tail<3>().norm(), 0.0, 1e-12);
  // Rolled 90 deg right wing down (body y -> down, body z -> west): the rotor force
  // along body -z points east, so holding still takes f_a = -f_u = 3 N west.
  a.R_ned_from_body << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // Rx(+90 deg)
  w.thrust_N = 3.0;
  const Wrench6 rolled = make_label(model, a, b, w);
  EXPECT_NEAR(rolled(1), -3.0, 1e-12);
  EXPECT_NEAR(rolled(2), -2.0 * model.gravity_mps2, 1e-12);
}

TEST(LabelMaker, GapsRepeatsAndNonFiniteSamplesGiveNoLabel) {
  LabelMaker labels(NominalModel{});
  StateSample s;
  AppliedWrench w;
  s.step = 10;
  EXPECT_FALSE(labels.push(s, w).valid);  // first
  s.step = 11;
  EXPECT_TRUE(labels.push(s, w).valid);
  s.step = 13;
  EXPECT_FALSE(labels.push(s, w).valid);  // gap
  s.step = 13;
  EXPECT_FALSE(labels.push(s, w).valid);  // repeat
  s.step = 14;
  EXPECT_TRUE(labels.push(s, w).valid);
  s.step = 15;
  s.velocity_ned_mps.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(labels.push(s, w).valid);
  s.step = 16;
  s.velocity_ned_mps.x() = 0.0;
  EXPECT_FALSE(labels.push(s, w).valid);  // its predecessor was broken
  s.step = 17;
  w.thrust_N = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(labels.push(s, w).valid);
  s.step = 18;
  w.thrust_N = 1.0;
  EXPECT_TRUE(labels.push(s, w).valid);
  labels.reset();
  s.step = 19;
  EXPECT_FALSE(labels.push(s, w).valid);
}

}  // namespace
}  // namespace tf::esn
