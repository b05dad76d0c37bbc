#pragma once
// The value a trajectory hands to a controller at one instant. Frames and units follow
// docs/conventions.md: NED inertial frame, SI units, yaw psi of the ZYX Euler angles.
#include <cstdint>
#include <optional>

#include <Eigen/Core>

namespace tf::trajectory {

/// What the controller is asked to track.
enum class ReferenceMode : std::uint8_t {
  /// Position, its derivatives and yaw (flat outputs, thesis Assumption 4.3.1/5.2.1).
  kPosition = 0,
  /// Attitude only, position loop off (thesis 4.6.2, "attitude controlled flight").
  kAttitude = 1,
};

/// Attitude reference for ReferenceMode::kAttitude. The desired frame D is the body
/// frame the vehicle should have: R_ned_from_desired is the thesis R_d^i.
struct AttitudeReference {
  Eigen::Matrix3d R_ned_from_desired = Eigen::Matrix3d::Identity();
  /// Angular velocity of D w.r.t. NED, expressed in D (thesis D omega_{d/i}), rad/s.
  Eigen::Vector3d angular_velocity_desired_radps = Eigen::Vector3d::Zero();
  /// Its time derivative, expressed in D, rad/s^2.
  Eigen::Vector3d angular_acceleration_desired_radps2 = Eigen::Vector3d::Zero();
  /// Collective thrust to hold while the position loop is off; unset means "hover
  /// thrust" (estimated mass times g), N.
  std::optional<double> thrust_N;
};

/// Reference at one instant. In kPosition mode the controller uses the translational
/// derivatives up to snap (jerk and snap feed the desired angular velocity and
/// acceleration) and yaw with two derivatives. In kAttitude mode it uses `attitude`;
/// the position fields then carry the point the maneuver is centred on (for logging).
struct ReferencePoint {
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_ned_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d jerk_ned_mps3 = Eigen::Vector3d::Zero();
  Eigen::Vector3d snap_ned_mps4 = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  double yaw_acceleration_radps2 = 0.0;
  ReferenceMode mode = ReferenceMode::kPosition;
  AttitudeReference attitude;  ///< used only when mode == kAttitude

  /// k-th time derivative of the position (k = 0 position ... 4 snap).
  const Eigen::Vector3d& position_derivative(int k) const;
  Eigen::Vector3d& position_derivative(int k);
  /// k-th time derivative of yaw (k = 0, 1, 2).
  double yaw_derivative(int k) const;
  double& yaw_derivative(int k);
};

/// Number of position derivatives carried by a ReferencePoint (position .. snap).
inline constexpr int kPositionDerivatives = 5;
/// Number of yaw derivatives carried (yaw, rate, acceleration).
inline constexpr int kYawDerivatives = 3;

}  // namespace tf::trajectory
