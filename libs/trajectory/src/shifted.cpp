#include "tf/trajectory/shifted.hpp"

#include <stdexcept>

namespace tf::trajectory {

ShiftedTrajectory::ShiftedTrajectory(std::shared_ptr<const Trajectory> inner, const Eigen::Vector3d& offset_ned_m)
    : inner_(std::move(inner)), offset_ned_m_(offset_ned_m) {
  if (!inner_) throw std::invalid_argument("ShiftedTrajectory: no trajectory to shift");
  if (!offset_ned_m_.allFinite()) throw std::invalid_argument("ShiftedTrajectory: offset_ned_m must be finite");
}

ReferencePoint ShiftedTrajectory::sample(double t_s) const {
  ReferencePoint p = inner_->sample(t_s);
  p.position_ned_m += offset_ned_m_;
  return p;
}

}  // namespace tf::trajectory
