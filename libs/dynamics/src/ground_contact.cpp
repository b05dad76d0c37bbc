#include "tf/dynamics/ground_contact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "validation.hpp"

namespace tf::dynamics {

void GroundContactParams::validate() const {
  detail::require_closed("ground_contact.contact_tolerance_m", contact_tolerance_m, 0.0, 1.0);
  detail::require_open_closed("ground_contact.landing_speed_max_mps", landing_speed_max_mps, 0.0, 100.0);
  params::check_fields<GroundContactParams>(*this, kCrashFields, "ground_contact.");
  detail::require_closed("ground_contact.touchdown_speed_max_mps", touchdown_speed_max_mps, landing_speed_max_mps,
                         100.0);
}

double tilt_from_vertical_rad(const Eigen::Matrix3d& R) {
  // e3 . (R e3) = R(2, 2).
  return std::acos(std::clamp(R(2, 2), -1.0, 1.0));
}

RigidBodyState resting_state(const RigidBodyState& x) {
  RigidBodyState rest;
  rest.position_ned_m = x.position_ned_m;
  rest.position_ned_m.z() = 0.0;
  // ZYX yaw of R = Rz(psi) Ry(theta) Rx(phi): psi = atan2(R10, R00) (valid off gimbal lock;
  // at exactly +-90 deg pitch the yaw is arbitrary and this picks one).
  const double yaw_rad = std::atan2(x.R_ned_from_body(1, 0), x.R_ned_from_body(0, 0));
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  // clang-format off
  rest.R_ned_from_body << c,  -s,  0.0,
                          s,   c,  0.0,
                          0.0, 0.0, 1.0;
  // clang-format on
  return rest;  // velocity and angular velocity default to zero
}

}  // namespace tf::dynamics
