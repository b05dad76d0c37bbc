#pragma once
// Plain value types shared by the plant, the disturbance models, the controllers and
// the services. Frames: NED inertial, FRD body; R_ned_from_body maps body vectors to
// NED. All quantities SI. See docs/conventions.md.
#include <array>
#include <Eigen/Core>

namespace tf::dynamics {

/// Kinematic state of the rigid body.
struct RigidBodyState {
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_ned_from_body = Eigen::Matrix3d::Identity();
  Eigen::Vector3d angular_velocity_body_radps = Eigen::Vector3d::Zero();
};

/// What the environment does to the vehicle during one control period (held constant
/// over the physics sub-steps). Produced by tf::disturbance, consumed by the plant.
struct DisturbanceInput {
  /// Lumped external force f_a in NED (thesis 2.1), N. Excludes drag, which the plant
  /// computes from the air-relative velocity below.
  Eigen::Vector3d force_ned_N = Eigen::Vector3d::Zero();
  /// Lumped external torque tau_a in the body frame (thesis 2.1), N m.
  Eigen::Vector3d torque_body_Nm = Eigen::Vector3d::Zero();
  /// Ground effect T_IGE / T_OGE applied to the current total rotor thrust (App. A).
  double thrust_ratio = 1.0;
  /// Velocity of the air mass in NED, m/s; drag acts on velocity minus this.
  Eigen::Vector3d wind_velocity_ned_mps = Eigen::Vector3d::Zero();
};

/// Collective thrust and body torques. Thrust is a magnitude >= 0 acting along body -z
/// (up for a level vehicle in NED): the body-frame force is [0, 0, -thrust_N].
struct ThrustTorque {
  double thrust_N = 0.0;
  Eigen::Vector3d torque_body_Nm = Eigen::Vector3d::Zero();
};

/// Rotor angular speeds, rad/s, in the mixer's rotor order (docs/conventions.md).
using RotorSpeeds = std::array<double, 4>;

}  // namespace tf::dynamics
