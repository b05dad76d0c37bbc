#pragma once
// A seeded manual pilot flying in a PX4-style position mode (thesis Sec. 3.4.2: D1-D3
// were flown "through manual flight ... using a joystick or gamepad" with PX4 in the
// loop). The pilot holds a stick deflection for a random time, then moves it; the
// deflection is a velocity setpoint (horizontal up to max_speed_mps, climb/descent
// limited separately), sometimes the stick is released (brake to hover). The reference
// follows the setpoint as PX4's velocity loop does: acceleration demand k_v (v_sp - v),
// limited in norm (horizontal: the tilt limit, a = g tan(tilt)) and reached with a
// bounded jerk. Unlike the minimum-snap rest-to-rest legs of PilotTrajectory, the flight
// is continuous, spends long stretches at high speed (drag) and at the acceleration
// limit (large tilt), and changes attitude as fast as the jerk limit allows.
// Walls: when the stopping point (v^2 / 2a) of an axis would leave the box, the pilot
// turns back (a new deflection pointing into the box).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tf/trajectory/minimum_snap.hpp"
#include "tf/trajectory/trajectory.hpp"

namespace tf::dataset {

struct StickPilotParams {
  std::uint64_t seed = 1;
  double duration_s = 60.0;
  Eigen::Vector3d box_min_ned_m{-40.0, -40.0, -12.0};
  Eigen::Vector3d box_max_ned_m{40.0, 40.0, -3.0};
  double min_altitude_m = 1.5;           ///< the reference never goes lower
  double max_speed_mps = 8.0;            ///< full horizontal stick (thesis D1: up to 8 m/s)
  double max_climb_mps = 3.0;            ///< PX4 MPC_Z_VEL_MAX_UP default 3 m/s
  double max_descent_mps = 1.0;          ///< PX4 MPC_Z_VEL_MAX_DN default 1 m/s
  double max_acceleration_mps2 = 6.87;   ///< horizontal; g tan 35 deg (PX4 manual tilt limit)
  double max_vertical_acceleration_mps2 = 4.0;
  double max_jerk_mps3 = 30.0;           ///< norm of the reference jerk
  double velocity_gain_per_s = 2.0;      ///< k_v of the acceleration demand
  double max_yaw_rate_radps = 1.5;
  double max_yaw_acceleration_radps2 = 4.0;
  double hold_min_s = 0.5;               ///< a stick deflection is held uniform in [min, max]
  double hold_max_s = 4.0;
  double release_probability = 0.15;     ///< chance a new deflection is "stick centred"
  double min_speed_fraction = 0.2;       ///< deflection magnitude uniform in [min, 1]
  double yaw_probability = 0.4;          ///< chance a new deflection also yaws

  /// Throws std::invalid_argument naming the field and the accepted range.
  void validate() const;
};

class StickTrajectory final : public trajectory::Trajectory {
 public:
  explicit StickTrajectory(const StickPilotParams& params);

  trajectory::ReferencePoint sample(double t_s) const override;
  double duration_s() const override { return static_cast<double>(steps_.size() - 1) * kStepS; }

  /// Where the flight starts (hovering), NED, m.
  const trajectory::Waypoint& start() const { return start_; }
  /// Peak |v| and |a| of the reference on its 10 ms grid.
  double peak_speed_mps() const { return peak_speed_mps_; }
  double peak_acceleration_mps2() const { return peak_acceleration_mps2_; }

  static constexpr double kStepS = 0.01;  ///< grid of the reference (constant jerk within a step)

 private:
  struct Step {
    Eigen::Vector3d p, v, a, j;  // j holds over [t_k, t_k+1)
    double yaw, yaw_rate, yaw_acc;
  };
  std::vector<Step> steps_;
  trajectory::Waypoint start_;
  double peak_speed_mps_ = 0.0;
  double peak_acceleration_mps2_ = 0.0;
};

}  // namespace tf::dataset
