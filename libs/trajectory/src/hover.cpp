#include "tf/trajectory/hover.hpp"

#include <stdexcept>

namespace tf::trajectory {

HoverTrajectory::HoverTrajectory(const Eigen::Vector3d& position_ned_m, double yaw_rad,
                                 double duration_s)
    : duration_s_(duration_s) {
  if (!(duration_s > 0.0)) {
    throw std::invalid_argument("HoverTrajectory: duration_s must be > 0 (or +infinity)");
  }
  if (!position_ned_m.allFinite()) {
    throw std::invalid_argument("HoverTrajectory: position_ned_m must be finite");
  }
  point_.position_ned_m = position_ned_m;
  point_.yaw_rad = yaw_rad;
}

ReferencePoint HoverTrajectory::sample(double /*t_s*/) const { return point_; }

}  // namespace tf::trajectory
