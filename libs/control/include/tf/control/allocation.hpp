#pragma once
// Control allocation: collective thrust and body torques -> rotor speeds, through the
// exact inverse of the mixer (2.4) from tf::dynamics, with a saturation strategy that
// keeps what matters most for staying in the air.
//
// Priorities (highest first): collective thrust, roll/pitch torque, yaw torque.
//  1. T is clamped to what four rotors can give with no torque: [4 c_T w_min^2, 4 c_T w_max^2].
//  2. Squared speeds are affine in the torques: w^2 = M^-1 [T, 0, 0, 0] + s_rp A + s_y B
//     with A = M^-1 [0, tau_x, tau_y, 0], B = M^-1 [0, 0, 0, tau_z]. s_rp is the largest
//     scale in [0, 1] that keeps every w_i^2 in [w_min^2, w_max^2] with s_y = 0 (it is 1
//     unless roll/pitch alone saturate, in which case both are scaled by the same factor,
//     keeping the direction of the roll/pitch torque).
//  3. With s_rp fixed, s_y is the largest scale in [0, 1] that stays feasible: yaw gets
//     whatever room is left, so it is the first thing given up.
// Every step is feasible by construction (s = 0 is), so the result never exceeds the
// rotor limits and the thrust is exactly the clamped T. Closed form, no iteration, no
// allocation.
#include <Eigen/Core>

#include "tf/dynamics/mixer.hpp"
#include "tf/dynamics/types.hpp"

namespace tf::control {

struct AllocationResult {
  dynamics::RotorSpeeds rotor_speed_radps{};
  /// Thrust and torques the rotor speeds produce (forward mixer).
  dynamics::ThrustTorque achieved;
  double roll_pitch_scale = 1.0;  ///< s_rp
  double yaw_scale = 1.0;         ///< s_y
  bool thrust_clamped = false;
  /// Anything reduced (thrust clamp, s_rp < 1 or s_y < 1).
  bool saturated() const { return thrust_clamped || roll_pitch_scale < 1.0 || yaw_scale < 1.0; }
};

class PriorityAllocator {
 public:
  /// Throws std::invalid_argument unless 0 <= min_speed < max_speed (finite).
  PriorityAllocator(const dynamics::Mixer& mixer, double min_speed_radps, double max_speed_radps);

  AllocationResult allocate(const dynamics::ThrustTorque& command) const;

  double max_thrust_N() const;
  double min_thrust_N() const;

 private:
  dynamics::Mixer mixer_;
  Eigen::Matrix4d inverse_;  // M^-1
  double min_speed_sq_;
  double max_speed_sq_;
};

}  // namespace tf::control
