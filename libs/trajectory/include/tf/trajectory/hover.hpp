#pragma once
// Hold a point and a heading.
#include <Eigen/Core>

#include "tf/trajectory/trajectory.hpp"

namespace tf::trajectory {

class HoverTrajectory final : public Trajectory {
 public:
  /// Holds position_ned_m with yaw_rad for duration_s (default: open-ended).
  explicit HoverTrajectory(const Eigen::Vector3d& position_ned_m, double yaw_rad = 0.0,
                           double duration_s = kOpenEnded);
  ReferencePoint sample(double t_s) const override;
  double duration_s() const override { return duration_s_; }

 private:
  ReferencePoint point_;
  double duration_s_;
};

}  // namespace tf::trajectory
