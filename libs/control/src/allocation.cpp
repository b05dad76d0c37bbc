// Priority allocation thrust > roll/pitch > yaw, see allocation.hpp.
#include "tf/control/allocation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tf::control {
namespace {

using Vec4 = Eigen::Vector4d;

/// Largest s in [0, 1] with lo <= base_i + s dir_i <= hi for all i, given that s = 0
/// is feasible (base inside the box).
double max_feasible_scale(const Vec4& base, const Vec4& dir, double lo, double hi) {
  double s = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (dir(i) > 0.0) {
      s = std::min(s, (hi - base(i)) / dir(i));
    } else if (dir(i) < 0.0) {
      s = std::min(s, (lo - base(i)) / dir(i));
    }
  }
  return std::clamp(s, 0.0, 1.0);
}

}  // namespace

PriorityAllocator::PriorityAllocator(const dynamics::Mixer& mixer, double min_speed_radps,
                                     double max_speed_radps)
    : mixer_(mixer), inverse_(mixer.inverse_matrix()) {
  if (!(min_speed_radps >= 0.0) || !std::isfinite(min_speed_radps)) {
    throw std::invalid_argument("PriorityAllocator: min_speed_radps must be finite and >= 0, got " +
                                std::to_string(min_speed_radps));
  }
  if (!(max_speed_radps > min_speed_radps) || !std::isfinite(max_speed_radps)) {
    throw std::invalid_argument("PriorityAllocator: max_speed_radps must be finite and > min_speed_radps, got " +
                                std::to_string(max_speed_radps));
  }
  min_speed_sq_ = min_speed_radps * min_speed_radps;
  max_speed_sq_ = max_speed_radps * max_speed_radps;
}

double PriorityAllocator::max_thrust_N() const {
  return 4.0 * mixer_.thrust_coefficient_N_per_radps2() * max_speed_sq_;
}

double PriorityAllocator::min_thrust_N() const {
  return 4.0 * mixer_.thrust_coefficient_N_per_radps2() * min_speed_sq_;
}

AllocationResult PriorityAllocator::allocate(const dynamics::ThrustTorque& command) const {
  AllocationResult out;
  // 1. Collective first.
  const double thrust = std::clamp(command.thrust_N, min_thrust_N(), max_thrust_N());
  out.thrust_clamped = thrust != command.thrust_N;
  const Vec4 base = inverse_.col(0) * thrust;
  // 2. Roll/pitch, then 3. yaw, each scaled into the remaining room.
  const Vec4 roll_pitch =
      inverse_.col(1) * command.torque_body_Nm.x() + inverse_.col(2) * command.torque_body_Nm.y();
  const Vec4 yaw = inverse_.col(3) * command.torque_body_Nm.z();
  out.roll_pitch_scale = max_feasible_scale(base, roll_pitch, min_speed_sq_, max_speed_sq_);
  const Vec4 with_roll_pitch = base + out.roll_pitch_scale * roll_pitch;
  out.yaw_scale = max_feasible_scale(with_roll_pitch, yaw, min_speed_sq_, max_speed_sq_);
  const Vec4 speed_sq = with_roll_pitch + out.yaw_scale * yaw;

  dynamics::RotorSpeedsSquared w2{};
  for (int i = 0; i < 4; ++i) {
    // Clamp only removes rounding (the box constraint holds by construction).
    const double sq = std::clamp(speed_sq(i), min_speed_sq_, max_speed_sq_);
    w2[static_cast<std::size_t>(i)] = sq;
    out.rotor_speed_radps[static_cast<std::size_t>(i)] = std::sqrt(sq);
  }
  out.achieved = mixer_.thrust_torque_from_squared(w2);
  return out;
}

}  // namespace tf::control
