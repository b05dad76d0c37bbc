#pragma once
// A seeded generator of pilot-like flights for the Ch. 3 data sets (the thesis flew
// AirSim by gamepad; we fly our plant along what a pilot would do): random waypoints
// inside a box, joined by minimum-snap pieces (libs/trajectory), with random segment
// speeds, occasional pauses (a pilot letting go of the sticks) and random yaw. Every
// chunk of waypoints is time-stretched until its sampled peak speed and acceleration
// are within the limits, so "up to 8 m/s" is a guarantee, not a hope.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "tf/trajectory/minimum_snap.hpp"
#include "tf/trajectory/trajectory.hpp"

namespace tf::dataset {

struct PilotTrajectoryParams {
  std::uint64_t seed = 1;
  double duration_s = 60.0;  ///< total flight time (the last chunk may end a bit later)
  /// Box the waypoints are drawn in, NED, m (down is negative above the ground).
  Eigen::Vector3d box_min_ned_m{-20.0, -20.0, -10.0};
  Eigen::Vector3d box_max_ned_m{20.0, 20.0, -2.0};
  double max_speed_mps = 8.0;         ///< peak |v| of the reference
  double max_acceleration_mps2 = 6.0; ///< peak |a| of the reference
  /// Distance between consecutive waypoints is drawn uniformly from this range, m.
  double min_leg_m = 3.0;
  double max_leg_m = 25.0;
  /// A leg's average speed is drawn uniformly in [min, 1] * max_speed / 2.2 (the peak of a
  /// rest-to-rest 7th-order segment is ~2.2 times its average; larger peaks get stretched).
  double min_speed_fraction = 0.2;
  double max_yaw_step_rad = 1.5;      ///< |yaw change| per leg, uniform
  std::uint32_t waypoints_per_chunk = 8;  ///< legs between rest points (pauses)
  double pause_max_s = 1.5;           ///< hover time at a rest point, uniform in [0, max]
  /// Minimum-snap pieces overshoot their waypoints; a chunk whose sampled reference
  /// leaves the box by more than this margin (per axis, m) or comes closer to the
  /// ground than min_altitude_m is redrawn.
  double box_margin_m = 2.0;
  double min_altitude_m = 1.0;

  /// Throws std::invalid_argument naming the field and the accepted range.
  void validate() const;
};

/// Chunks of minimum-snap trajectories flown one after the other; each chunk starts and
/// ends at rest (zero velocity, acceleration and jerk), with a hover between chunks.
class PilotTrajectory final : public trajectory::Trajectory {
 public:
  explicit PilotTrajectory(const PilotTrajectoryParams& params);

  trajectory::ReferencePoint sample(double t_s) const override;
  double duration_s() const override { return start_s_.back(); }

  /// First waypoint (where the vehicle should start, hovering), NED, m.
  const trajectory::Waypoint& start() const { return start_; }
  /// Peak speed / acceleration of the reference sampled every 10 ms (for tests and logs).
  double peak_speed_mps() const { return peak_speed_mps_; }
  double peak_acceleration_mps2() const { return peak_acceleration_mps2_; }

 private:
  struct Piece {
    std::shared_ptr<const trajectory::MinimumSnapTrajectory> snap;  // null: a hover
    trajectory::Waypoint hold;
  };
  std::vector<Piece> pieces_;
  std::vector<double> start_s_;  // size pieces + 1
  trajectory::Waypoint start_;
  double peak_speed_mps_ = 0.0;
  double peak_acceleration_mps2_ = 0.0;
};

}  // namespace tf::dataset
