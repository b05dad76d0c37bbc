#pragma once
// Minimum-snap trajectories through waypoints: piecewise 7th-order polynomials in
// x, y, z and yaw that minimise sum_i int |p''''(t)|^2 dt (Mellinger & Kumar 2011).
//
// Solution method: for min int (p^(k))^2 the optimal spline is made of polynomials of
// degree 2k-1 = 7 that are C^(2k-2) = C^6 at interior waypoints (Euler-Lagrange; the
// position constraint at a knot only lets the 7th derivative jump). With the position
// at both ends of every segment, derivatives 1..3 prescribed at the two end points and
// continuity of derivatives 1..6 at every interior waypoint, the 8N coefficients of N
// segments are fixed by exactly 8N linear equations, which are the optimality
// conditions of the QP. We solve that square system with a pivoted QR (Eigen) once per
// trajectory; the same factorisation serves x, y, z and yaw.
//
// Segment times are either given or allocated from the distance (see
// allocate_segment_durations). Endpoints are at rest up to jerk by default; snap at the
// endpoints is free (not zero), so join a hover through a TrajectorySequence blend to
// keep snap continuous there.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "tf/trajectory/trajectory.hpp"

namespace tf::trajectory {

struct Waypoint {
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};

struct MinimumSnapParams {
  std::vector<Waypoint> waypoints;           ///< at least 2
  /// One duration per segment (waypoints.size() - 1 entries, each > 0); leave empty
  /// to allocate them with allocate_segment_durations() and the fields below.
  std::vector<double> segment_durations_s;
  double nominal_speed_mps = 1.0;            ///< > 0, used only for allocation
  double nominal_yaw_rate_radps = 1.0;       ///< > 0, used only for allocation
  double min_segment_duration_s = 0.5;       ///< > 0, used only for allocation
  /// Prescribed velocity, acceleration and jerk at the first / last waypoint (NED).
  std::array<Eigen::Vector3d, 3> start_derivatives_ned{
      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 3> end_derivatives_ned{
      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

  void validate() const;
};

/// Time allocation used when no durations are given: each segment gets
/// T_i = max(min_duration, |p_{i+1} - p_i| / nominal_speed, |yaw_{i+1} - yaw_i| / yaw_rate),
/// i.e. the nominal speed is the segment's average speed (the peak of a rest-to-rest
/// 7th-order segment is about 2.2 times the average).
std::vector<double> allocate_segment_durations(const std::vector<Waypoint>& waypoints,
                                               double nominal_speed_mps,
                                               double nominal_yaw_rate_radps,
                                               double min_segment_duration_s);

class MinimumSnapTrajectory final : public Trajectory {
 public:
  /// 7th-order coefficients in normalised segment time s = (t - t_i) / T_i, column per
  /// output (x, y, z, yaw): q(s) = sum_k c(k, j) s^k.
  using SegmentCoefficients = Eigen::Matrix<double, 8, 4>;

  /// Throws std::invalid_argument on bad parameters or a singular system.
  explicit MinimumSnapTrajectory(const MinimumSnapParams& params);

  ReferencePoint sample(double t_s) const override;
  double duration_s() const override { return segment_start_s_.back(); }

  /// Start time of every segment plus the end time (size = segments + 1).
  const std::vector<double>& knot_times_s() const { return segment_start_s_; }
  const std::vector<SegmentCoefficients>& coefficients() const { return coefficients_; }
  /// The objective: sum over segments of int |snap_xyz|^2 dt, (m/s^4)^2 s (exact).
  double snap_cost() const;

 private:
  std::vector<double> segment_start_s_;  // cumulative; size N + 1
  std::vector<double> durations_s_;
  std::vector<SegmentCoefficients> coefficients_;
};

/// Exact int_0^T |d^4 q / dt^4|^2 dt of the first three columns of one segment.
double segment_snap_cost(const MinimumSnapTrajectory::SegmentCoefficients& c, double duration_s);

}  // namespace tf::trajectory
