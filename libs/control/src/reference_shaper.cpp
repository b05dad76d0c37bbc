#include "tf/control/reference_shaper.hpp"

#include <algorithm>
#include <cmath>

namespace tf::control {

namespace {
/// Offsets below this are done: the last sliver is dropped rather than approached
/// asymptotically, m.
constexpr double kArrived_m = 1e-4;
}  // namespace

void ReferenceShaper::reset() {
  shaping_ = false;
  offset_ned_m_.setZero();
  offset_rate_ned_mps_.setZero();
  offset_accel_ned_mps2_.setZero();
}

bool ReferenceShaper::retarget(const Eigen::Vector3d& flown_ned_m, const Eigen::Vector3d& target_ned_m) {
  const Eigen::Vector3d offset = flown_ned_m - target_ned_m;
  // While shaping, every new setpoint continues the approach from where the flown
  // reference is (no jump back); otherwise only jumps beyond step_max_m are shaped.
  if (!shaping_ && !(offset.norm() > params_.step_max_m)) return false;
  shaping_ = true;
  offset_ned_m_ = offset;
  return true;
}

void ReferenceShaper::apply(trajectory::ReferencePoint& reference, double dt_s) {
  if (!shaping_) return;
  if (dt_s > 0.0) {
    const double distance_m = offset_ned_m_.norm();
    const double a_max = params_.approach_acceleration_mps2;
    // The speed from which a_max still stops at zero offset, capped at the approach speed.
    const double speed_mps = std::min(params_.approach_speed_mps, std::sqrt(2.0 * a_max * distance_m));
    const Eigen::Vector3d wanted_rate =
        distance_m > 0.0 ? Eigen::Vector3d(-offset_ned_m_ / distance_m * speed_mps) : Eigen::Vector3d::Zero();
    Eigen::Vector3d change = wanted_rate - offset_rate_ned_mps_;
    const double change_mps = change.norm();
    if (change_mps > a_max * dt_s) change *= a_max * dt_s / change_mps;
    offset_rate_ned_mps_ += change;
    offset_accel_ned_mps2_ = change / dt_s;
    const Eigen::Vector3d next = offset_ned_m_ + offset_rate_ned_mps_ * dt_s;
    if (next.norm() < kArrived_m || next.dot(offset_ned_m_) <= 0.0) {
      reset();
      return;
    }
    offset_ned_m_ = next;
  }
  if (reference.mode != trajectory::ReferenceMode::kPosition) return;
  reference.position_ned_m += offset_ned_m_;
  reference.velocity_ned_mps += offset_rate_ned_mps_;
  reference.acceleration_ned_mps2 += offset_accel_ned_mps2_;
}

}  // namespace tf::control
