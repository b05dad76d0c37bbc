#pragma once
// Ground contact with the plane z = 0 (NED, ground below means z > 0 is underground).
//
// Model: a unilateral constraint, not a spring. The vehicle's reference point (centre
// of mass; leg height is not modelled) is either
//  - resting: held at z = 0 with zero velocity and angular velocity and a level attitude
//    that keeps its yaw (the legs carry it; friction holds it against horizontal forces
//    and torques). It lifts off at the first physics step in which the net vertical
//    force points up (thrust * thrust_ratio > weight + downward disturbance), or
//  - airborne: integrated by RKMK4. If a step ends with z > 0, the step is a touch-down:
//    z is put back to 0 and the vehicle becomes resting. The touch-down speed |v| decides
//    the event: a landing if |v| <= landing_speed_max_mps, otherwise a hard touch-down
//    (the plant does not model crash dynamics).
// So z <= 0 holds for every state the plant reports. A touch-down faster than
// touchdown_speed_max_mps, or with the body tilted more than ground_tilt_max_rad from
// level, is a crash: the plant records the first one (Plant::crash()) and goes on
// resting there. With `ground = kNone` there is no plane: nothing touches down.
#include <optional>

#include <Eigen/Core>

#include "tf/dynamics/types.hpp"
#include "tf/params/fields.hpp"

namespace tf::dynamics {

struct GroundContactParams {
  /// An initial state with z >= -contact_tolerance_m starts resting on the ground, m.
  double contact_tolerance_m = 1e-6;
  /// Touch-downs at or below this speed are landings, faster ones hard touch-downs, m/s.
  double landing_speed_max_mps = 1.0;
  /// Touch-downs faster than this are crashes, m/s (per vehicle: `crash` in its file).
  double touchdown_speed_max_mps = 2.0;
  /// Touch-downs with the body z axis more than this from the vertical are crashes, rad.
  double ground_tilt_max_rad = 1.0;
  /// The ground plane z = 0, or none (a vehicle in free space; scenario key `ground`).
  bool plane = true;

  /// Throws std::invalid_argument naming the field (tolerance in [0, 1] m, speeds in
  /// (0, 100] m/s, touchdown_speed_max_mps >= landing_speed_max_mps, tilt in (0, pi]).
  void validate() const;
};

/// A vehicle file's `crash: {...}` (the other fields are not per vehicle).
/// touchdown_speed_max_mps must also be at least landing_speed_max_mps.
inline constexpr params::Field<GroundContactParams> kCrashFields[] = {
    {"touchdown_speed_max_mps", "m/s", &GroundContactParams::touchdown_speed_max_mps, params::open_closed(0.0, 100.0),
     "touch-downs faster than this are crashes"},
    {"ground_tilt_max_rad", "rad", &GroundContactParams::ground_tilt_max_rad,
     params::open_closed(0.0, 3.141592653589793), "touch-downs tilted more than this from the vertical are crashes"},
};

enum class ContactEventKind { kTakeOff, kLanding, kHardTouchdown };

struct ContactEvent {
  ContactEventKind kind = ContactEventKind::kTakeOff;
  /// End of the physics step in which it happened (start of it for a take-off), s.
  double time_s = 0.0;
  /// |v| just before the touch-down (0 for a take-off), m/s.
  double speed_mps = 0.0;
};

/// The first crash of a run.
struct Crash {
  double time_s = 0.0;            ///< end of the physics step of the touch-down, s
  double impact_speed_mps = 0.0;  ///< |v| just before it, m/s
  double tilt_rad = 0.0;          ///< body z axis from the vertical, rad
};

/// The body z axis's angle from the vertical, rad (0 level, pi upside down).
double tilt_from_vertical_rad(const Eigen::Matrix3d& R_ned_from_body);

/// The state of a vehicle resting at the point under x: z = 0, v = 0, w = 0, level
/// attitude with the yaw of x (R = Rz(yaw)).
RigidBodyState resting_state(const RigidBodyState& x);

}  // namespace tf::dynamics
