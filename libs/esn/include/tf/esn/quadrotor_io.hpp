#pragma once
// What the learner and the compensator read from the flight: one measured state sample
// and the wrench the controller applied, and the network input encoding (thesis 5.12b).
// Deliberately independent of tf::dynamics so the library stays Eigen + tf::math; the
// fields mirror tf::dynamics::RigidBodyState and ThrustTorque one to one.
#include <cstdint>

#include <Eigen/Core>

#include "tf/esn/types.hpp"

namespace tf::esn {

/// Measured rigid-body state at sample `step` (consecutive steps are T_s apart).
struct StateSample {
  std::uint64_t step = 0;
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_ned_from_body = Eigen::Matrix3d::Identity();
  Eigen::Vector3d angular_velocity_body_radps = Eigen::Vector3d::Zero();
  /// Mean measured acceleration (NED, gravity included, m/s^2) over the interval that
  /// ends at this sample: what the specific-force labels use (label_maker.hpp). Zero
  /// where nothing measures it; the velocity-difference labels ignore it.
  Eigen::Vector3d acceleration_ned_mps2 = Eigen::Vector3d::Zero();
};

/// Collective thrust (magnitude >= 0 along body -z, docs/conventions.md) and body
/// torque held by the controller over one sample interval.
struct AppliedWrench {
  double thrust_N = 0.0;
  Eigen::Vector3d torque_body_Nm = Eigen::Vector3d::Zero();
};

/// u = [p_z, v_ned (3), eta = (roll, pitch, yaw) ZYX (3), w_body (3)] (5.12b), SI units
/// (m, m/s, rad, rad/s). `input` must have size kQuadrotorInputCount. Allocation-free.
/// Yaw is atan2-wrapped to (-pi, pi] as in the thesis' eta; a vehicle that turns
/// through +-pi sees a jump in that input.
void encode_input(const StateSample& state, Eigen::Ref<Eigen::VectorXd> input);

/// True if every field of the sample is finite.
bool all_finite(const StateSample& state);
bool all_finite(const AppliedWrench& wrench);

}  // namespace tf::esn
