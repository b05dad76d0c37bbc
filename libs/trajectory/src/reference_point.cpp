// Indexed access to the derivative chains of a ReferencePoint (used by blending and
// by the tests that compare derivatives against finite differences).
#include "tf/trajectory/reference_point.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace tf::trajectory {
namespace {

[[noreturn]] void throw_bad_order(const char* what, int k, int max_k) {
  throw std::out_of_range(std::string(what) + " derivative order " + std::to_string(k) +
                          " outside [0, " + std::to_string(max_k) + "]");
}

}  // namespace

const Eigen::Vector3d& ReferencePoint::position_derivative(int k) const {
  switch (k) {
    case 0: return position_ned_m;
    case 1: return velocity_ned_mps;
    case 2: return acceleration_ned_mps2;
    case 3: return jerk_ned_mps3;
    case 4: return snap_ned_mps4;
    default: throw_bad_order("position", k, kPositionDerivatives - 1);
  }
}

Eigen::Vector3d& ReferencePoint::position_derivative(int k) {
  return const_cast<Eigen::Vector3d&>(std::as_const(*this).position_derivative(k));
}

double ReferencePoint::yaw_derivative(int k) const {
  switch (k) {
    case 0: return yaw_rad;
    case 1: return yaw_rate_radps;
    case 2: return yaw_acceleration_radps2;
    default: throw_bad_order("yaw", k, kYawDerivatives - 1);
  }
}

double& ReferencePoint::yaw_derivative(int k) {
  switch (k) {
    case 0: return yaw_rad;
    case 1: return yaw_rate_radps;
    case 2: return yaw_acceleration_radps2;
    default: throw_bad_order("yaw", k, kYawDerivatives - 1);
  }
}

}  // namespace tf::trajectory
