#pragma once
// One small interface for every flight control law (nominal geometric, adaptive
// geometric / log-map). A controller maps the measured rigid-body state and a reference
// to a collective thrust and body torques; allocation to rotor speeds is separate
// (allocation.hpp). Frames and signs: docs/conventions.md (NED, FRD, thrust >= 0 along
// body -z).
#include <cstdint>

#include <Eigen/Core>

#include "tf/dynamics/types.hpp"
#include "tf/trajectory/reference_point.hpp"

namespace tf::control {

using trajectory::ReferenceMode;
using trajectory::ReferencePoint;

/// Estimated lumped disturbance to cancel (thesis 5.10-5.11): the controller applies
/// f_u = f_bar - f_a_hat and tau_u = tau_bar - tau_a_hat, and builds the desired body
/// z-axis from the compensated f_u. Produced by a learner (ESN); zero by default.
struct DisturbanceCompensation {
  Eigen::Vector3d force_ned_N = Eigen::Vector3d::Zero();    ///< f_a_hat, NED
  Eigen::Vector3d torque_body_Nm = Eigen::Vector3d::Zero(); ///< tau_a_hat, body
};

/// Why the output is not exactly the control law's value, or what protected the
/// estimates, during the last update.
struct SaturationFlags {
  bool thrust_at_min = false;   ///< thrust clamped up to the minimum
  bool thrust_at_max = false;   ///< thrust clamped down to the maximum
  /// |f| (the commanded thrust vector) was ~0, so the desired body z-axis could not be
  /// taken from it; the current body z-axis was kept.
  bool thrust_direction_degenerate = false;
  bool mass_projection_active = false;     ///< Prop. 4.4.1 projection changed m_bar'
  bool inertia_projection_active = false;  ///< Prop. 4.5.2 projection changed J_bar'
  /// The collective was cut below |f| because the body thrust axis is far from the
  /// commanded force direction (AdaptiveGeometricParams::thrust_axis_error_blend_*).
  bool thrust_reduced_for_attitude = false;
};

/// Everything a log or a test wants to see after an update.
struct ControllerStatus {
  ReferenceMode mode = ReferenceMode::kPosition;
  /// p~ = p - p_ref (4.4)/(5.8a), NED, m.
  Eigen::Vector3d position_error_ned_m = Eigen::Vector3d::Zero();
  /// Velocity error: v - v_r (4.5) for the adaptive law, v - v_ref (5.8b) for the
  /// nominal one, NED, m/s.
  Eigen::Vector3d velocity_error_ned_mps = Eigen::Vector3d::Zero();
  /// Attitude error vector: log(R^T R_d)^vee (4.11) or 1/2 (R_d^T R - R^T R_d)^vee
  /// (5.8c), rad. Note the opposite sign conventions of the two laws.
  Eigen::Vector3d attitude_error_rad = Eigen::Vector3d::Zero();
  /// Angular velocity error, body frame: R^T R_d w_d - w (4.12) or w - R^T R_d w_d
  /// (5.8d), rad/s.
  Eigen::Vector3d angular_velocity_error_body_radps = Eigen::Vector3d::Zero();
  /// Geodesic angle between R and R_d, |log(R^T R_d)|, rad, in [0, pi].
  double attitude_error_angle_rad = 0.0;
  Eigen::Matrix3d R_ned_from_desired = Eigen::Matrix3d::Identity();
  /// Desired angular velocity / acceleration expressed in the desired frame D.
  Eigen::Vector3d angular_velocity_desired_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration_desired_radps2 = Eigen::Vector3d::Zero();
  /// Commanded thrust force vector in NED after compensation (f in 4.1, f_u in 5.10), N.
  Eigen::Vector3d thrust_vector_ned_N = Eigen::Vector3d::Zero();
  /// Estimates in use (constant nominal values for non-adaptive laws).
  double mass_estimate_kg = 0.0;
  Eigen::Matrix3d inertia_estimate_kgm2 = Eigen::Matrix3d::Zero();
  SaturationFlags saturation;
  std::uint64_t update_count = 0;
};

class Controller {
 public:
  virtual ~Controller() = default;

  /// One control step: `state` is the measured state, `reference` the sample at the
  /// same instant, dt_s (>= 0, finite) the time since the previous update, used to
  /// integrate adaptive laws (0 on the first call is fine). Allocation-free.
  /// Throws std::invalid_argument if dt_s is negative or not finite.
  virtual dynamics::ThrustTorque update(const dynamics::RigidBodyState& state,
                                        const ReferencePoint& reference, double dt_s) = 0;
  /// Status of the last update.
  virtual const ControllerStatus& status() const = 0;
  /// Sets the feed-forward compensation used from the next update on (held).
  virtual void set_compensation(const DisturbanceCompensation& compensation) = 0;
  /// Back to the state right after construction (estimates to their initial values).
  virtual void reset() = 0;

 protected:
  Controller() = default;
  Controller(const Controller&) = default;
  Controller& operator=(const Controller&) = default;
  Controller(Controller&&) = default;
  Controller& operator=(Controller&&) = default;
};

}  // namespace tf::control
