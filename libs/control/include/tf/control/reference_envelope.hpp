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

#include "tf/params/fields.hpp"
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

/// `reference_envelope: {...}` of a vehicle file or a scenario. Also checked by validate():
/// max > min on every axis of the flight volume, approach_speed_mps <= speed_max_mps,
/// approach_acceleration_mps2 <= acceleration_max_mps2.
inline constexpr params::Field<ReferenceEnvelopeParams> kReferenceEnvelopeFields[] = {
    {"flight_volume_min_ned_m", "m", &ReferenceEnvelopeParams::flight_volume_min_ned_m, params::finite(),
     "flight volume, lower corner (NED)"},
    {"flight_volume_max_ned_m", "m", &ReferenceEnvelopeParams::flight_volume_max_ned_m, params::finite(),
     "flight volume, upper corner (NED; z = 0 is the ground)"},
    {"speed_max_mps", "m/s", &ReferenceEnvelopeParams::speed_max_mps, params::open_closed(0.0, 1e3),
     "position mode: largest |v|"},
    {"acceleration_max_mps2", "m/s^2", &ReferenceEnvelopeParams::acceleration_max_mps2,
     params::open_closed(0.0, 1e4), "position mode: largest |a|"},
    {"jerk_max_mps3", "m/s^3", &ReferenceEnvelopeParams::jerk_max_mps3, params::open_closed(0.0, 1e6),
     "position mode: largest |jerk|"},
    {"snap_max_mps4", "m/s^4", &ReferenceEnvelopeParams::snap_max_mps4, params::open_closed(0.0, 1e8),
     "position mode: largest |snap|"},
    {"yaw_rate_max_radps", "rad/s", &ReferenceEnvelopeParams::yaw_rate_max_radps, params::open_closed(0.0, 1e3),
     "position mode: largest |yaw rate|"},
    {"yaw_acceleration_max_radps2", "rad/s^2", &ReferenceEnvelopeParams::yaw_acceleration_max_radps2,
     params::open_closed(0.0, 1e5), "position mode: largest |yaw acceleration|"},
    {"tilt_max_rad", "rad", &ReferenceEnvelopeParams::tilt_max_rad, params::open_closed(0.0, 3.141592653589793),
     "attitude mode: largest angle of the desired body z axis from the vertical"},
    {"angular_rate_max_radps", "rad/s", &ReferenceEnvelopeParams::angular_rate_max_radps,
     params::open_closed(0.0, 1e3), "attitude mode: largest |w_d|"},
    {"angular_acceleration_max_radps2", "rad/s^2", &ReferenceEnvelopeParams::angular_acceleration_max_radps2,
     params::open_closed(0.0, 1e5), "attitude mode: largest |w_d'|"},
    {"thrust_max_N", "N", &ReferenceEnvelopeParams::thrust_max_N, params::open_closed(0.0, 1e5),
     "attitude mode: largest collective thrust"},
    {"step_max_m", "m", &ReferenceEnvelopeParams::step_max_m, params::open_closed(0.0, 1e4),
     "a setpoint farther than this from the flown reference is approached, not stepped to"},
    {"approach_speed_mps", "m/s", &ReferenceEnvelopeParams::approach_speed_mps, params::open_closed(0.0, 1e3),
     "speed of that approach (<= speed_max_mps)"},
    {"approach_acceleration_mps2", "m/s^2", &ReferenceEnvelopeParams::approach_acceleration_mps2,
     params::open_closed(0.0, 1e4), "acceleration of that approach (<= acceleration_max_mps2)"},
    {"max_age_s", "s", &ReferenceEnvelopeParams::max_age_s, params::open_closed(0.0, 3600.0),
     "a setpoint stamped more than this before or after the controller's step is stale"},
    {"reject_failsafe_s", "s", &ReferenceEnvelopeParams::reject_failsafe_s, params::open_closed(0.0, 3600.0),
     "only refused setpoints for this long: failsafe"},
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
