#pragma once
// Rest-to-rest straight-line moves (take-off, landing, repositioning): the path
// p(t) = p0 + sigma(t/T) (p1 - p0) with the C^4 smooth step, so velocity,
// acceleration, jerk and snap are zero at both ends and the move joins a hover at
// either end with continuous derivatives up to snap without any blending.
#include <Eigen/Core>

#include "tf/trajectory/trajectory.hpp"

namespace tf::trajectory {

struct PointToPointParams {
  Eigen::Vector3d start_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_ned_m = Eigen::Vector3d::Zero();
  double start_yaw_rad = 0.0;
  double end_yaw_rad = 0.0;  ///< yaw follows the same smooth step (no wrapping)
  double duration_s = 1.0;   ///< > 0

  /// Throws std::invalid_argument naming the field and the expected range.
  void validate() const;
};

class PointToPointTrajectory final : public Trajectory {
 public:
  explicit PointToPointTrajectory(const PointToPointParams& params);
  ReferencePoint sample(double t_s) const override;
  double duration_s() const override { return params_.duration_s; }
  const PointToPointParams& params() const { return params_; }

 private:
  PointToPointParams params_;
};

/// Duration of a rest-to-rest move of length distance_m whose peak speed is
/// peak_speed_mps (both > 0): T = distance * 315 / (128 v_peak).
double point_to_point_duration_for_peak_speed(double distance_m, double peak_speed_mps);

/// Vertical take-off from ground_ned_m (usually z = 0) to altitude_m above it
/// (altitude > 0: the end point is ground - altitude e3 in NED) at heading yaw_rad.
PointToPointTrajectory make_takeoff(const Eigen::Vector3d& ground_ned_m, double altitude_m,
                                    double duration_s, double yaw_rad = 0.0);
/// Vertical descent from hover_ned_m down to the ground plane z = ground_z_ned_m.
PointToPointTrajectory make_landing(const Eigen::Vector3d& hover_ned_m, double duration_s,
                                    double yaw_rad = 0.0, double ground_z_ned_m = 0.0);

}  // namespace tf::trajectory
