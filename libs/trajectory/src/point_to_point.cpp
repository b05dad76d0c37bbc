// Rest-to-rest straight-line moves built on the C^4 smooth step.
#include "tf/trajectory/point_to_point.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tf/trajectory/smooth_step.hpp"

namespace tf::trajectory {

void PointToPointParams::validate() const {
  if (!start_ned_m.allFinite()) {
    throw std::invalid_argument("PointToPointParams.start_ned_m must be finite");
  }
  if (!end_ned_m.allFinite()) {
    throw std::invalid_argument("PointToPointParams.end_ned_m must be finite");
  }
  if (!std::isfinite(start_yaw_rad) || !std::isfinite(end_yaw_rad)) {
    throw std::invalid_argument("PointToPointParams.start_yaw_rad/end_yaw_rad must be finite");
  }
  if (!(duration_s > 0.0) || !std::isfinite(duration_s)) {
    throw std::invalid_argument("PointToPointParams.duration_s must be finite and > 0");
  }
}

PointToPointTrajectory::PointToPointTrajectory(const PointToPointParams& params)
    : params_(params) {
  params_.validate();
}

ReferencePoint PointToPointTrajectory::sample(double t_s) const {
  // Clamping inside smooth_step_c4_in_time holds the end points with zero derivatives.
  const std::array<double, 5> sigma = smooth_step_c4_in_time(t_s, 0.0, params_.duration_s);
  const Eigen::Vector3d delta = params_.end_ned_m - params_.start_ned_m;
  const double delta_yaw = params_.end_yaw_rad - params_.start_yaw_rad;
  ReferencePoint ref;
  ref.position_ned_m = params_.start_ned_m + sigma[0] * delta;
  for (int k = 1; k < kPositionDerivatives; ++k) {
    ref.position_derivative(k) = sigma[static_cast<std::size_t>(k)] * delta;
  }
  ref.yaw_rad = params_.start_yaw_rad + sigma[0] * delta_yaw;
  ref.yaw_rate_radps = sigma[1] * delta_yaw;
  ref.yaw_acceleration_radps2 = sigma[2] * delta_yaw;
  return ref;
}

double point_to_point_duration_for_peak_speed(double distance_m, double peak_speed_mps) {
  if (!(distance_m > 0.0) || !std::isfinite(distance_m)) {
    throw std::invalid_argument("point_to_point_duration_for_peak_speed: distance_m must be > 0");
  }
  if (!(peak_speed_mps > 0.0) || !std::isfinite(peak_speed_mps)) {
    throw std::invalid_argument(
        "point_to_point_duration_for_peak_speed: peak_speed_mps must be > 0");
  }
  return distance_m * kSmoothStepPeakSlope / peak_speed_mps;
}

PointToPointTrajectory make_takeoff(const Eigen::Vector3d& ground_ned_m, double altitude_m,
                                    double duration_s, double yaw_rad) {
  if (!(altitude_m > 0.0)) {
    throw std::invalid_argument("make_takeoff: altitude_m must be > 0 (height above ground)");
  }
  PointToPointParams p;
  p.start_ned_m = ground_ned_m;
  p.end_ned_m = ground_ned_m - altitude_m * Eigen::Vector3d::UnitZ();  // up is -z in NED
  p.start_yaw_rad = yaw_rad;
  p.end_yaw_rad = yaw_rad;
  p.duration_s = duration_s;
  return PointToPointTrajectory(p);
}

PointToPointTrajectory make_landing(const Eigen::Vector3d& hover_ned_m, double duration_s,
                                    double yaw_rad, double ground_z_ned_m) {
  if (!(hover_ned_m.z() < ground_z_ned_m)) {
    throw std::invalid_argument(
        "make_landing: hover_ned_m.z must be above the ground (z < ground_z_ned_m in NED)");
  }
  PointToPointParams p;
  p.start_ned_m = hover_ned_m;
  p.end_ned_m = Eigen::Vector3d(hover_ned_m.x(), hover_ned_m.y(), ground_z_ned_m);
  p.start_yaw_rad = yaw_rad;
  p.end_yaw_rad = yaw_rad;
  p.duration_s = duration_s;
  return PointToPointTrajectory(p);
}

}  // namespace tf::trajectory
