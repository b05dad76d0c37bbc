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
//    (the plant does not model crash dynamics; the caller decides what a crash means).
// So z <= 0 holds for every state the plant reports.
#include <Eigen/Core>

#include "tf/dynamics/types.hpp"

namespace tf::dynamics {

struct GroundContactParams {
  /// An initial state with z >= -contact_tolerance_m starts resting on the ground, m.
  double contact_tolerance_m = 1e-6;
  /// Touch-downs at or below this speed are landings, faster ones hard touch-downs, m/s.
  double landing_speed_max_mps = 1.0;

  /// Throws std::invalid_argument naming the field (tolerance in [0, 1] m, speed in
  /// (0, 100] m/s).
  void validate() const;
};

enum class ContactEventKind { kTakeOff, kLanding, kHardTouchdown };

struct ContactEvent {
  ContactEventKind kind = ContactEventKind::kTakeOff;
  /// End of the physics step in which it happened (start of it for a take-off), s.
  double time_s = 0.0;
  /// |v| just before the touch-down (0 for a take-off), m/s.
  double speed_mps = 0.0;
};

/// The state of a vehicle resting at the point under x: z = 0, v = 0, w = 0, level
/// attitude with the yaw of x (R = Rz(yaw)).
RigidBodyState resting_state(const RigidBodyState& x);

}  // namespace tf::dynamics
