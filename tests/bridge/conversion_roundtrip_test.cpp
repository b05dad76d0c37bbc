// Every IDL <-> library conversion of libs/bridge, value -> message -> CDR bytes (as
// the wire and the MCAP logs carry them) -> message -> value, compared exactly: a
// distributed run reproduces an embedded one bit for bit only if nothing here rounds.
// Seeded values, so a failure repeats.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include <Eigen/Geometry>

#include "tf/bridge/messages.hpp"
#include "tf/bridge/reference.hpp"
#include "tf/bridge/snapshot.hpp"
#include "tf/dds/cdr_codec.hpp"

namespace tf::bridge {
namespace {

struct Values {
  std::mt19937_64 rng{20261221};
  double next() { return std::uniform_real_distribution<double>(-50.0, 50.0)(rng); }
  Eigen::Vector3d vec3() { return {next(), next(), next()}; }
  Eigen::Matrix3d rotation() { return Eigen::Quaterniond(next(), next(), next(), next()).normalized().toRotationMatrix(); }
};

/// The decoded sample owns its sequences; keep it alive while the message is read.
template <class Message>
dds::DecodedSample<Message> through_cdr(const Message& m) {
  const std::vector<std::byte> bytes = dds::encode(m);
  return dds::decode<Message>(bytes);
}

const Stamp kStamp{3, 1234, 12.34, 987654321};

template <class Message>
void expect_stamp(const Message& m) {
  EXPECT_EQ(read_stamp(m).vehicle_id, kStamp.vehicle_id);
  EXPECT_EQ(read_stamp(m).step, kStamp.step);
  EXPECT_EQ(read_stamp(m).sim_time_s, kStamp.sim_time_s);
  EXPECT_EQ(read_stamp(m).source_wall_time_ns, kStamp.source_wall_time_ns);
}

TEST(BridgeRoundTrip, VehicleState) {
  Values v;
  dynamics::RigidBodyState s;
  s.position_ned_m = v.vec3();
  s.velocity_ned_mps = v.vec3();
  s.R_ned_from_body = v.rotation();
  s.angular_velocity_body_radps = v.vec3();
  VehicleStateExtras e;
  e.acceleration_ned_mps2 = v.vec3();
  e.rotor_speed_radps = {v.next(), v.next(), v.next(), v.next()};
  e.mass_kg = v.next();
  e.on_ground = true;
  const auto decoded = through_cdr(to_message(kStamp, s, e));
    const auto& m = decoded.get();
  expect_stamp(m);
  const dynamics::RigidBodyState back = rigid_body_state(m);
  EXPECT_EQ(back.position_ned_m, s.position_ned_m);
  EXPECT_EQ(back.velocity_ned_mps, s.velocity_ned_mps);
  EXPECT_EQ(back.R_ned_from_body, s.R_ned_from_body) << "the row-major matrix travels, not the quaternion";
  EXPECT_EQ(back.angular_velocity_body_radps, s.angular_velocity_body_radps);
  const VehicleStateExtras extras = vehicle_state_extras(m);
  EXPECT_EQ(extras.acceleration_ned_mps2, e.acceleration_ned_mps2);
  EXPECT_EQ(extras.rotor_speed_radps, e.rotor_speed_radps);
  EXPECT_EQ(extras.mass_kg, e.mass_kg);
  EXPECT_EQ(extras.on_ground, e.on_ground);
}

TEST(BridgeRoundTrip, ActuatorCommandInEveryMode) {
  Values v;
  for (const sim::ControlMode mode : {sim::ControlMode::kPosition, sim::ControlMode::kAttitude,
                                      sim::ControlMode::kOpenLoop, sim::ControlMode::kFailsafeLevel,
                                      sim::ControlMode::kFailsafeDescent}) {
    ActuatorCommand c;
    c.thrust_torque.thrust_N = v.next();
    c.thrust_torque.torque_body_Nm = v.vec3();
    c.rotor_speed_cmd_radps = {v.next(), v.next(), v.next(), v.next()};
    c.mode = mode;
    c.controller_id = "geometric_adaptive";
    const auto decoded = through_cdr(to_message(kStamp, c));
    const auto& m = decoded.get();
    expect_stamp(m);
    const ActuatorCommand back = actuator_command(m);
    EXPECT_EQ(back.thrust_torque.thrust_N, c.thrust_torque.thrust_N);
    EXPECT_EQ(back.thrust_torque.torque_body_Nm, c.thrust_torque.torque_body_Nm);
    EXPECT_EQ(back.rotor_speed_cmd_radps, c.rotor_speed_cmd_radps);
    EXPECT_EQ(back.mode, mode);
    EXPECT_EQ(back.controller_id, c.controller_id);
  }
}

TEST(BridgeRoundTrip, TheLibraryEnumsMapByNameToTheIdl) {
  // By name, not by value: the two enums are free to differ in order.
  EXPECT_EQ(to_message(sim::ControlMode::kPosition), trustfly_CONTROL_MODE_POSITION);
  EXPECT_EQ(to_message(sim::ControlMode::kAttitude), trustfly_CONTROL_MODE_ATTITUDE);
  EXPECT_EQ(to_message(sim::ControlMode::kOpenLoop), trustfly_CONTROL_MODE_OPEN_LOOP);
  EXPECT_EQ(to_message(sim::ControlMode::kFailsafeLevel), trustfly_CONTROL_MODE_FAILSAFE_LEVEL);
  EXPECT_EQ(to_message(sim::ControlMode::kFailsafeDescent), trustfly_CONTROL_MODE_FAILSAFE_DESCENT);
  EXPECT_EQ(to_message(disturbance::GroundEffectModel::kNone), trustfly_GROUND_EFFECT_NONE);
  EXPECT_EQ(to_message(disturbance::GroundEffectModel::kCheesemanBennett), trustfly_GROUND_EFFECT_CHEESEMAN_BENNETT);
  EXPECT_EQ(to_message(disturbance::GroundEffectModel::kConyers), trustfly_GROUND_EFFECT_CONYERS);
  EXPECT_THROW((void)control_mode(static_cast<trustfly_ControlMode>(7)), std::invalid_argument);
  EXPECT_THROW((void)ground_effect_model(static_cast<trustfly_GroundEffectModel>(3)), std::invalid_argument);
}

TEST(BridgeRoundTrip, DisturbanceWrenchWithItsComponents) {
  Values v;
  for (const auto model : {disturbance::GroundEffectModel::kNone, disturbance::GroundEffectModel::kCheesemanBennett,
                           disturbance::GroundEffectModel::kConyers}) {
    DisturbanceWrench w;
    w.total.force_ned_N = v.vec3();
    w.total.torque_body_Nm = v.vec3();
    w.total.thrust_ratio = v.next();
    w.total.wind_velocity_ned_mps = v.vec3();
    w.ground_effect_model = model;
    w.components = {{"dryden", v.vec3(), v.vec3()}, {"ground_effect", v.vec3(), v.vec3()}};
    std::vector<trustfly_WrenchComponent> storage;
    const auto decoded = through_cdr(to_message(kStamp, w, storage));
    const auto& m = decoded.get();
    expect_stamp(m);
    const DisturbanceWrench back = disturbance_wrench(m);
    EXPECT_EQ(back.total.force_ned_N, w.total.force_ned_N);
    EXPECT_EQ(back.total.torque_body_Nm, w.total.torque_body_Nm);
    EXPECT_EQ(back.total.thrust_ratio, w.total.thrust_ratio);
    EXPECT_EQ(back.total.wind_velocity_ned_mps, w.total.wind_velocity_ned_mps);
    EXPECT_EQ(back.ground_effect_model, model);
    ASSERT_EQ(back.components.size(), w.components.size());
    for (std::size_t i = 0; i < w.components.size(); ++i) {
      EXPECT_EQ(back.components[i].source, w.components[i].source);
      EXPECT_EQ(back.components[i].force_ned_N, w.components[i].force_ned_N);
      EXPECT_EQ(back.components[i].torque_body_Nm, w.components[i].torque_body_Nm);
    }
    EXPECT_EQ(disturbance_total(m).force_ned_N, w.total.force_ned_N);
  }
  DisturbanceWrench too_many;
  too_many.components.resize(9);
  std::vector<trustfly_WrenchComponent> storage;
  EXPECT_THROW((void)to_message(kStamp, too_many, storage), std::invalid_argument);
}

TEST(BridgeRoundTrip, ReferenceSetpointInBothModes) {
  Values v;
  trajectory::ReferencePoint r;
  r.position_ned_m = v.vec3();
  r.velocity_ned_mps = v.vec3();
  r.acceleration_ned_mps2 = v.vec3();
  r.jerk_ned_mps3 = v.vec3();
  r.snap_ned_mps4 = v.vec3();
  r.yaw_rad = v.next();
  r.yaw_rate_radps = v.next();
  r.yaw_acceleration_radps2 = v.next();
  r.attitude.angular_velocity_desired_radps = v.vec3();
  r.attitude.angular_acceleration_desired_radps2 = v.vec3();
  r.attitude.thrust_N = 12.5;
  for (const auto mode : {trajectory::ReferenceMode::kPosition, trajectory::ReferenceMode::kAttitude}) {
    r.mode = mode;
    const auto decoded = through_cdr(to_message(kStamp, r));
    const auto& m = decoded.get();
    expect_stamp(m);
    const trajectory::ReferencePoint back = reference_point(m);
    EXPECT_EQ(back.mode, mode);
    for (int k = 0; k < trajectory::kPositionDerivatives; ++k)
      EXPECT_EQ(back.position_derivative(k), r.position_derivative(k)) << "derivative " << k;
    for (int k = 0; k < trajectory::kYawDerivatives; ++k) EXPECT_EQ(back.yaw_derivative(k), r.yaw_derivative(k));
    EXPECT_EQ(back.attitude.angular_velocity_desired_radps, r.attitude.angular_velocity_desired_radps);
    EXPECT_EQ(back.attitude.angular_acceleration_desired_radps2, r.attitude.angular_acceleration_desired_radps2);
    EXPECT_EQ(back.attitude.thrust_N, r.attitude.thrust_N);
    const sim::ReceivedSetpoint received = received_setpoint(m);
    EXPECT_TRUE(received.message_check.accepted());
    EXPECT_EQ(received.vehicle_id, kStamp.vehicle_id);
    EXPECT_EQ(received.step, kStamp.step);
    EXPECT_EQ(received.reference.position_ned_m, r.position_ned_m);
  }
  // The desired attitude travels as a quaternion: equal to rounding, not bit for bit.
  r.attitude.R_ned_from_desired = v.rotation();
  const trajectory::ReferencePoint back = reference_point(through_cdr(to_message(kStamp, r)).get());
  EXPECT_TRUE(back.attitude.R_ned_from_desired.isApprox(r.attitude.R_ned_from_desired, 1e-14));
}

TEST(BridgeRoundTrip, AReceivedSetpointThatIsNoReferenceIsRefusedNotDecoded) {
  trustfly_ReferenceSetpoint m = to_message(kStamp, trajectory::ReferencePoint{});
  m.mode = trustfly_CONTROL_MODE_OPEN_LOOP;
  const sim::ReceivedSetpoint received = received_setpoint(m);
  EXPECT_EQ(received.message_check.reason, control::SetpointReject::kUnknownMode);
  EXPECT_THROW((void)reference_point(m), std::invalid_argument);
}

TEST(BridgeRoundTrip, EsnSnapshotAndResidual) {
  Values v;
  std::vector<double> weights(6 * 4);
  for (double& w : weights) w = v.next();
  esn::SnapshotView view;
  view.version = 7;
  view.trained_through_step = 1200;
  view.reservoir_fingerprint = 0xfeedbeefULL;
  view.feature_count = 4;
  view.output_count = 6;
  view.weights_rowmajor = weights;
  const SnapshotStats stats{500, v.next(), v.next(), v.next()};
  const auto decoded = through_cdr(to_message(kStamp, view, stats));
    const auto& m = decoded.get();
  expect_stamp(m);
  const esn::SnapshotView back = snapshot_view(m);
  EXPECT_EQ(back.version, view.version);
  EXPECT_EQ(back.trained_through_step, view.trained_through_step);
  EXPECT_EQ(back.reservoir_fingerprint, view.reservoir_fingerprint);
  EXPECT_EQ(back.feature_count, view.feature_count);
  EXPECT_EQ(back.output_count, view.output_count);
  ASSERT_EQ(back.weights_rowmajor.size(), weights.size());
  for (std::size_t i = 0; i < weights.size(); ++i) EXPECT_EQ(back.weights_rowmajor[i], weights[i]);
  const SnapshotStats back_stats = snapshot_stats(m);
  EXPECT_EQ(back_stats.window_samples, stats.window_samples);
  EXPECT_EQ(back_stats.train_residual_rms, stats.train_residual_rms);
  EXPECT_EQ(back_stats.condition_number, stats.condition_number);
  EXPECT_EQ(back_stats.train_time_s, stats.train_time_s);

  ResidualReport report;
  for (int i = 0; i < 6; ++i) report.prediction[i] = v.next();
  report.label_valid = true;
  for (int i = 0; i < 6; ++i) report.label[i] = v.next();
  report.snapshot_version = 7;
  const ResidualReport back_report = residual_report(through_cdr(to_message(kStamp, report)).get());
  EXPECT_EQ(back_report.prediction, report.prediction);
  EXPECT_EQ(back_report.label_valid, report.label_valid);
  EXPECT_EQ(back_report.label, report.label);
  EXPECT_EQ(back_report.snapshot_version, report.snapshot_version);
}

}  // namespace
}  // namespace tf::bridge
