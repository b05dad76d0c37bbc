#pragma once
// A trajectory moved by a constant NED offset: each vehicle of a fleet flies the same
// shape in its own place (scenario key `offset_ned_m`). Derivatives are unchanged; an
// attitude-only maneuver keeps its attitude and moves the point it is centred on.
#include <memory>

#include <Eigen/Core>

#include "tf/trajectory/trajectory.hpp"

namespace tf::trajectory {

class ShiftedTrajectory final : public Trajectory {
 public:
  ShiftedTrajectory(std::shared_ptr<const Trajectory> inner, const Eigen::Vector3d& offset_ned_m);
  ReferencePoint sample(double t_s) const override;
  double duration_s() const override { return inner_->duration_s(); }

 private:
  std::shared_ptr<const Trajectory> inner_;
  Eigen::Vector3d offset_ned_m_;
};

}  // namespace tf::trajectory
