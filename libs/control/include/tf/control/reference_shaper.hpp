#pragma once
// Turns a jump of the reference position into an approach: when a new setpoint lies
// farther than step_max_m from the position being flown, the flown reference is the
// setpoint plus an offset that starts at (flown - setpoint) and decays to zero with
// bounded speed and acceleration (a second-order rate limiter). Because the offset is
// relative to the setpoint, a setpoint that keeps moving is still followed, and once the
// offset is gone the setpoint passes through unchanged, bit for bit. Small steps (a
// streamed trajectory) are never shaped. Pure and allocation-free.
#include <Eigen/Core>

#include "tf/trajectory/reference_point.hpp"

namespace tf::control {

struct ReferenceShaperParams {
  double step_max_m = 1.0;
  double approach_speed_mps = 1.0;
  double approach_acceleration_mps2 = 2.0;
};

class ReferenceShaper {
 public:
  explicit ReferenceShaper(const ReferenceShaperParams& params) : params_(params) {}

  /// A new setpoint at `target_ned_m` replaces the one flown, whose (shaped) position is
  /// `flown_ned_m`. Returns true when the jump is shaped.
  bool retarget(const Eigen::Vector3d& flown_ned_m, const Eigen::Vector3d& target_ned_m);
  /// Advances the offset by dt_s (>= 0) and adds it to `reference` (position mode only).
  void apply(trajectory::ReferencePoint& reference, double dt_s);

  bool shaping() const { return shaping_; }
  const Eigen::Vector3d& offset_ned_m() const { return offset_ned_m_; }
  void reset();

 private:
  ReferenceShaperParams params_;
  bool shaping_ = false;
  Eigen::Vector3d offset_ned_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d offset_rate_ned_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d offset_accel_ned_mps2_ = Eigen::Vector3d::Zero();
};

}  // namespace tf::control
