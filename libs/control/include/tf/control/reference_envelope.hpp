#pragma once
// The envelope every external reference (trustfly/reference/setpoint) must lie in before
// a controller flies it: finite fields, a position inside the flight volume, and
// derivatives, yaw rate, attitude-mode tilt, body rates and thrust within the vehicle's
// limits. Scenario trajectories are not checked: they are ours and validated at load.
// Pure and allocation-free (the check runs in the control loop).
#include <cstddef>
#include <cstdint>
#include <span>

#include <Eigen/Core>

#include "tf/trajectory/reference_point.hpp"

namespace tf::control {

/// Limits of an external reference. The defaults suit a ~1 kg quadrotor in a 100 m box;
/// configs/vehicles/*.yaml (`reference_envelope`) sets them per airframe and a scenario's
/// `reference_envelope` section overrides any of them (docs/scenarios.md).
struct ReferenceEnvelopeParams {
  /// The flight volume, NED, m: min <= position <= max on every axis (z = 0 is the ground).
  Eigen::Vector3d flight_volume_min_ned_m{-50.0, -50.0, -30.0};
  Eigen::Vector3d flight_volume_max_ned_m{50.0, 50.0, 0.0};
  /// Bounds on the Euclidean norm of each position derivative (position mode).
  double speed_max_mps = 5.0;
  double acceleration_max_mps2 = 10.0;
  double jerk_max_mps3 = 100.0;
  double snap_max_mps4 = 1000.0;
  double yaw_rate_max_radps = 3.0;
  double yaw_acceleration_max_radps2 = 30.0;
  /// Attitude mode: angle of the desired body z axis from the vertical, rad.
  double tilt_max_rad = 0.8;
  /// Attitude mode: |w_d| and |w_d'|.
  double angular_rate_max_radps = 6.0;
  double angular_acceleration_max_radps2 = 60.0;
  /// Attitude mode: collective thrust (<= 0 in a setpoint means hover thrust), N.
  double thrust_max_N = 20.0;
  /// A setpoint farther than this from the reference being flown is not followed as a
  /// step: the flown reference approaches it at approach_speed_mps, m.
  double step_max_m = 1.0;
  double approach_speed_mps = 1.0;
  double approach_acceleration_mps2 = 2.0;
  /// A setpoint stamped more than this before (or after) the controller's step is stale, s.
  double max_age_s = 1.0;
  /// Setpoints rejected without a valid one in between for this long: failsafe, s.
  double reject_failsafe_s = 0.5;

  /// Throws std::invalid_argument naming the field and the expected range.
  void validate() const;
};

/// Why a setpoint was refused. The numeric values index
/// ControllerStatus.setpoints_rejected_by_reason (docs/topics.md): append only.
enum class SetpointReject : std::uint8_t {
  kNone = 0,
  kWrongVehicle = 1,
  kStale = 2,
  kOutOfOrder = 3,
  kUnknownMode = 4,
  kNotFinite = 5,
  kBadQuaternion = 6,
  kOutsideVolume = 7,
  kSpeed = 8,
  kAcceleration = 9,
  kJerk = 10,
  kSnap = 11,
  kYawRate = 12,
  kYawAcceleration = 13,
  kTilt = 14,
  kAngularRate = 15,
  kAngularAcceleration = 16,
  kThrust = 17,
};
inline constexpr std::size_t kSetpointRejectCount = 18;

/// Short name of a reason ("speed", "outside flight volume", ...).
const char* to_string(SetpointReject reason);

struct SetpointVerdict {
  SetpointReject reason = SetpointReject::kNone;
  /// The offending field (IDL name) and its value against the limit, when that applies.
  const char* field = "";
  double value = 0.0;
  double limit = 0.0;
  bool accepted() const { return reason == SetpointReject::kNone; }
};

/// Checks a decoded reference against the envelope (finite fields first).
SetpointVerdict check_reference(const trajectory::ReferencePoint& reference, const ReferenceEnvelopeParams& params);

/// "<reason> <field> <value> > <limit>" into `out` (NUL-terminated, truncated to fit);
/// no allocation.
void describe(const SetpointVerdict& verdict, std::span<char> out);

}  // namespace tf::control
