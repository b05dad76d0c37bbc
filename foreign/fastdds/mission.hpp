#pragma once
// A short waypoint mission, flown by a foreign program through trustfly's reference
// topic. Pure logic (no DDS): fed the received vehicle state, it returns the reference to
// publish. Each leg is a minimum-jerk move from where the previous leg ended to the next
// waypoint; the waypoint counts as reached once the reference has arrived there and the
// received position is within the tolerance. Then the next leg starts.
//
// Frames and units as in trustfly's docs/conventions.md: NED inertial frame, metres,
// seconds (simulation time, taken from the received samples).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace tf::foreign {

using Vec3 = std::array<double, 3>;

struct MissionParams {
  std::vector<Vec3> waypoints_ned_m;  ///< flown in order; at least one
  double tolerance_m = 0.2;           ///< reached when |p - waypoint| < tolerance
  double cruise_speed_mps = 1.0;      ///< peak speed of each minimum-jerk leg
  double min_leg_duration_s = 2.0;    ///< shortest leg, so short hops stay gentle
  double yaw_rad = 0.0;               ///< heading held throughout

  /// Throws std::invalid_argument naming the field and the expected range.
  void validate() const;
};

/// The reference at one instant (position mode): flat outputs and their derivatives.
struct MissionSetpoint {
  Vec3 position_ned_m{};
  Vec3 velocity_ned_mps{};
  Vec3 acceleration_ned_mps2{};
  Vec3 jerk_ned_mps3{};
  Vec3 snap_ned_mps4{};
  double yaw_rad = 0.0;
};

struct WaypointReached {
  std::size_t index = 0;
  double sim_time_s = 0.0;
  double error_m = 0.0;  ///< |p - waypoint| when it counted as reached
};

class WaypointMission {
 public:
  explicit WaypointMission(MissionParams params);

  /// Feeds one received state (its simulation time and position) and returns the
  /// reference to fly now. The first call starts the first leg at that position.
  /// Once every waypoint is reached it keeps returning the last one.
  MissionSetpoint update(double sim_time_s, const Vec3& position_ned_m);

  bool done() const noexcept { return reached_.size() == params_.waypoints_ned_m.size(); }
  /// Index of the waypoint being flown to (== size when done).
  std::size_t current_index() const noexcept { return reached_.size(); }
  const std::vector<WaypointReached>& reached() const noexcept { return reached_; }
  const MissionParams& params() const noexcept { return params_; }

  /// Duration of a minimum-jerk leg of this length: the peak speed of
  /// s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 is 1.875 d / T, so T = 1.875 d / v_cruise,
  /// but never shorter than min_leg_duration_s.
  double leg_duration_s(double distance_m) const;

 private:
  void start_leg(double sim_time_s, const Vec3& from_ned_m);
  MissionSetpoint reference_at(double sim_time_s) const;

  MissionParams params_;
  bool started_ = false;
  Vec3 leg_from_ned_m_{};
  double leg_start_s_ = 0.0;
  double leg_duration_s_ = 0.0;
  std::vector<WaypointReached> reached_;
};

/// Parses "x,y,z;x,y,z;..." (NED metres). Throws std::invalid_argument on bad text.
std::vector<Vec3> parse_waypoints(const std::string& text);

}  // namespace tf::foreign
