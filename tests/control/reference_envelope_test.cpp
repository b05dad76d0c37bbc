// The reference envelope (every limit and the finite check, each refusal naming its
// field) and the shaper (a jump becomes a bounded approach; small steps pass unchanged).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <string>

#include "tf/control/reference_envelope.hpp"
#include "tf/control/reference_shaper.hpp"

namespace tf::control {
namespace {

using trajectory::ReferenceMode;
using trajectory::ReferencePoint;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

ReferencePoint hover_at(double z_m) {
  ReferencePoint r;
  r.position_ned_m = Eigen::Vector3d(0.0, 0.0, z_m);
  return r;
}

TEST(ReferenceEnvelope, AcceptsAReferenceInsideEveryLimit) {
  ReferencePoint r = hover_at(-2.0);
  r.velocity_ned_mps = Eigen::Vector3d(1.0, 1.0, 0.0);
  r.acceleration_ned_mps2 = Eigen::Vector3d(0.5, 0.0, 0.0);
  r.yaw_rate_radps = 0.5;
  EXPECT_TRUE(check_reference(r, ReferenceEnvelopeParams{}).accepted());
}

TEST(ReferenceEnvelope, RefusesEachNonFiniteFieldByName) {
  struct Case {
    const char* field;
    void (*spoil)(ReferencePoint&);
  };
  const Case cases[] = {
      {"position_ned_m", [](ReferencePoint& r) { r.position_ned_m.x() = kNaN; }},
      {"velocity_ned_mps", [](ReferencePoint& r) { r.velocity_ned_mps.y() = kInf; }},
      {"acceleration_ned_mps2", [](ReferencePoint& r) { r.acceleration_ned_mps2.z() = -kInf; }},
      {"jerk_ned_mps3", [](ReferencePoint& r) { r.jerk_ned_mps3.x() = kNaN; }},
      {"snap_ned_mps4", [](ReferencePoint& r) { r.snap_ned_mps4.x() = kNaN; }},
      {"yaw_rad", [](ReferencePoint& r) { r.yaw_rad = kNaN; }},
      {"yaw_rate_radps", [](ReferencePoint& r) { r.yaw_rate_radps = kInf; }},
      {"yaw_accel_radps2", [](ReferencePoint& r) { r.yaw_acceleration_radps2 = kNaN; }},
      {"thrust_N", [](ReferencePoint& r) { r.attitude.thrust_N = kNaN; }},
      {"angular_velocity_desired_radps",
       [](ReferencePoint& r) { r.attitude.angular_velocity_desired_radps.x() = kNaN; }},
  };
  for (const auto& c : cases) {
    ReferencePoint r = hover_at(-2.0);
    c.spoil(r);
    const SetpointVerdict v = check_reference(r, ReferenceEnvelopeParams{});
    EXPECT_EQ(v.reason, SetpointReject::kNotFinite) << c.field;
    EXPECT_STREQ(v.field, c.field);
  }
}

TEST(ReferenceEnvelope, RefusesPositionsOutsideTheFlightVolume) {
  const ReferenceEnvelopeParams p;
  ReferencePoint far = hover_at(-2.0);
  far.position_ned_m.x() = 1e6;
  const SetpointVerdict v = check_reference(far, p);
  EXPECT_EQ(v.reason, SetpointReject::kOutsideVolume);
  EXPECT_EQ(v.value, 1e6);
  EXPECT_EQ(v.limit, p.flight_volume_max_ned_m.x());
  EXPECT_EQ(check_reference(hover_at(0.5), p).reason, SetpointReject::kOutsideVolume) << "below the ground";
  EXPECT_TRUE(check_reference(hover_at(0.0), p).accepted()) << "on the ground is inside";
}

TEST(ReferenceEnvelope, RefusesEachDerivativeAboveItsLimit) {
  const ReferenceEnvelopeParams p;
  struct Case {
    SetpointReject reason;
    void (*spoil)(ReferencePoint&, const ReferenceEnvelopeParams&);
  };
  const Case cases[] = {
      {SetpointReject::kSpeed,
       [](ReferencePoint& r, const ReferenceEnvelopeParams& q) { r.velocity_ned_mps.x() = 1.01 * q.speed_max_mps; }},
      {SetpointReject::kAcceleration,
       [](ReferencePoint& r, const ReferenceEnvelopeParams& q) {
         r.acceleration_ned_mps2 = Eigen::Vector3d(1, 1, 1) * q.acceleration_max_mps2 / std::sqrt(2.9);
       }},
      {SetpointReject::kJerk,
       [](ReferencePoint& r, const ReferenceEnvelopeParams& q) { r.jerk_ned_mps3.z() = -2 * q.jerk_max_mps3; }},
      {SetpointReject::kSnap,
       [](ReferencePoint& r, const ReferenceEnvelopeParams& q) { r.snap_ned_mps4.y() = 2 * q.snap_max_mps4; }},
      {SetpointReject::kYawRate,
       [](ReferencePoint& r, const ReferenceEnvelopeParams& q) { r.yaw_rate_radps = -2 * q.yaw_rate_max_radps; }},
      {SetpointReject::kYawAcceleration,
       [](ReferencePoint& r, const ReferenceEnvelopeParams& q) {
         r.yaw_acceleration_radps2 = 2 * q.yaw_acceleration_max_radps2;
       }},
  };
  for (const auto& c : cases) {
    ReferencePoint r = hover_at(-2.0);
    c.spoil(r, p);
    EXPECT_EQ(check_reference(r, p).reason, c.reason) << to_string(c.reason);
  }
}

TEST(ReferenceEnvelope, AttitudeModeChecksTiltRatesAndThrust) {
  const ReferenceEnvelopeParams p;
  ReferencePoint r = hover_at(-2.0);
  r.mode = ReferenceMode::kAttitude;
  r.velocity_ned_mps.x() = 100.0;  // not used in attitude mode
  EXPECT_TRUE(check_reference(r, p).accepted());
  const double tilt = p.tilt_max_rad + 0.05;
  r.attitude.R_ned_from_desired = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
  SetpointVerdict v = check_reference(r, p);
  EXPECT_EQ(v.reason, SetpointReject::kTilt);
  EXPECT_NEAR(v.value, tilt, 1e-12);
  r.attitude.R_ned_from_desired.setIdentity();
  r.attitude.angular_velocity_desired_radps.z() = 2 * p.angular_rate_max_radps;
  EXPECT_EQ(check_reference(r, p).reason, SetpointReject::kAngularRate);
  r.attitude.angular_velocity_desired_radps.setZero();
  r.attitude.angular_acceleration_desired_radps2.x() = 2 * p.angular_acceleration_max_radps2;
  EXPECT_EQ(check_reference(r, p).reason, SetpointReject::kAngularAcceleration);
  r.attitude.angular_acceleration_desired_radps2.setZero();
  r.attitude.thrust_N = 2 * p.thrust_max_N;
  EXPECT_EQ(check_reference(r, p).reason, SetpointReject::kThrust);
}

TEST(ReferenceEnvelope, DescribeNamesReasonFieldValueAndLimit) {
  char text[64];
  describe({SetpointReject::kSpeed, "velocity_ned_mps", 12.5, 5.0}, text);
  EXPECT_STREQ(text, "speed: velocity_ned_mps 12.5 > 5");
  describe({SetpointReject::kNotFinite, "thrust_N", 0.0, 0.0}, text);
  EXPECT_STREQ(text, "not finite: thrust_N");
  char tiny[8];
  describe({SetpointReject::kOutsideVolume, "position_ned_m", 1e6, 50}, tiny);
  EXPECT_EQ(std::string(tiny).size(), 7u) << "truncated, terminated";
}

TEST(ReferenceEnvelope, ValidateNamesTheField) {
  ReferenceEnvelopeParams p;
  p.flight_volume_max_ned_m.z() = p.flight_volume_min_ned_m.z();
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reference_envelope.flight_volume_max_ned_m[2]"), std::string::npos);
  }
  p = ReferenceEnvelopeParams{};
  p.approach_speed_mps = 2 * p.speed_max_mps;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = ReferenceEnvelopeParams{};
  p.speed_max_mps = kNaN;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(ReferenceShaper, SmallStepsPassThroughUnchanged) {
  ReferenceShaper shaper({1.0, 1.0, 2.0});
  EXPECT_FALSE(shaper.retarget(Eigen::Vector3d(0, 0, -2), Eigen::Vector3d(0.5, 0, -2)));
  ReferencePoint r = hover_at(-2.0);
  r.position_ned_m.x() = 0.5;
  const ReferencePoint before = r;
  shaper.apply(r, 0.01);
  EXPECT_EQ(r.position_ned_m, before.position_ned_m);
  EXPECT_EQ(r.velocity_ned_mps, before.velocity_ned_mps);
}

TEST(ReferenceShaper, AJumpIsApproachedWithinSpeedAndAccelerationAndEndsExactly) {
  const ReferenceShaperParams params{1.0, 1.5, 2.0};
  ReferenceShaper shaper(params);
  const Eigen::Vector3d from(0, 0, -2), to(10, 0, -2);
  ASSERT_TRUE(shaper.retarget(from, to));
  const double dt = 0.01;
  Eigen::Vector3d previous = from, previous_velocity = Eigen::Vector3d::Zero();
  double peak_speed = 0.0;
  int steps = 0;
  for (; steps < 3000 && shaper.shaping(); ++steps) {
    ReferencePoint r = hover_at(-2.0);
    r.position_ned_m = to;
    shaper.apply(r, dt);
    const Eigen::Vector3d velocity = (r.position_ned_m - previous) / dt;
    ASSERT_LE(velocity.norm(), params.approach_speed_mps + 1e-9) << "step " << steps;
    ASSERT_LE((velocity - previous_velocity).norm() / dt, params.approach_acceleration_mps2 * 1.01 + 1e-6)
        << "step " << steps;
    ASSERT_GE(r.position_ned_m.x(), previous.x() - 1e-12) << "no overshoot backwards";
    ASSERT_LE(r.position_ned_m.x(), to.x() + 1e-12) << "no overshoot";
    peak_speed = std::max(peak_speed, velocity.norm());
    previous = r.position_ned_m;
    previous_velocity = velocity;
  }
  EXPECT_FALSE(shaper.shaping());
  EXPECT_NEAR(peak_speed, params.approach_speed_mps, 1e-9) << "cruises at the approach speed";
  // 10 m at 1.5 m/s with 2 m/s^2 ramps: 10 / 1.5 + 1.5 / 2 = 7.42 s.
  EXPECT_NEAR(steps * dt, 10.0 / 1.5 + 1.5 / 2.0, 0.1);
  ReferencePoint r = hover_at(-2.0);
  r.position_ned_m = to;
  shaper.apply(r, dt);
  EXPECT_EQ(r.position_ned_m, to) << "after the approach the setpoint passes unchanged";
}

TEST(ReferenceShaper, FollowsAMovingSetpointAfterAJump) {
  ReferenceShaper shaper({1.0, 2.0, 4.0});
  ASSERT_TRUE(shaper.retarget(Eigen::Vector3d(0, 0, -2), Eigen::Vector3d(5, 0, -2)));
  // The setpoint moves on at 0.5 m/s in y; its velocity is part of the flown reference.
  const double dt = 0.01;
  for (int k = 0; k < 1000 && shaper.shaping(); ++k) {
    ReferencePoint r = hover_at(-2.0);
    r.position_ned_m = Eigen::Vector3d(5, 0.5 * k * dt, -2);
    r.velocity_ned_mps = Eigen::Vector3d(0, 0.5, 0);
    shaper.apply(r, dt);
    ASSERT_NEAR(r.velocity_ned_mps.y(), 0.5, 1e-12);
  }
  EXPECT_FALSE(shaper.shaping());
}

}  // namespace
}  // namespace tf::control
