#include "tf/control/failsafe.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tf/params/checks.hpp"

namespace tf::control {

void FailsafeParams::validate() const {
  params::require_non_negative("failsafe.level_duration_s", level_duration_s);
  params::require_positive("failsafe.descent_speed_mps", descent_speed_mps);
  params::require_positive("failsafe.recovery_s", recovery_s);
}

Failsafe::Failsafe(const FailsafeParams& params) : params_(params) { params_.validate(); }

void Failsafe::trigger(double time_s, const dynamics::RigidBodyState& last_state) {
  on_time_since_s_.reset();
  if (entered_at_s_) return;
  entered_at_s_ = time_s;
  entry_state_ = last_state;
}

void Failsafe::input_on_time(double time_s) {
  if (!entered_at_s_) return;
  if (!on_time_since_s_) on_time_since_s_ = time_s;
  if (time_s - *on_time_since_s_ >= params_.recovery_s) {
    entered_at_s_.reset();
    on_time_since_s_.reset();
  }
}

FailsafePhase Failsafe::phase(double time_s) const {
  if (!entered_at_s_) return FailsafePhase::kInactive;
  return time_s - *entered_at_s_ < params_.level_duration_s ? FailsafePhase::kLevel : FailsafePhase::kDescent;
}

trajectory::ReferencePoint Failsafe::reference(double time_s) const {
  trajectory::ReferencePoint r;
  const Eigen::Matrix3d& R = entry_state_.R_ned_from_body;
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  r.position_ned_m = entry_state_.position_ned_m;
  r.yaw_rad = yaw;
  if (phase(time_s) != FailsafePhase::kDescent) {
    // Level attitude with the current heading, hover thrust (the controller's estimate).
    r.mode = trajectory::ReferenceMode::kAttitude;
    r.attitude.R_ned_from_desired = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return r;
  }
  // Descend vertically from where the failsafe began, at constant speed, to z = 0.
  const double t = time_s - *entered_at_s_ - params_.level_duration_s;
  const double z0 = entry_state_.position_ned_m.z();
  const double z = std::min(0.0, z0 + params_.descent_speed_mps * t);
  r.position_ned_m.z() = z;
  r.velocity_ned_mps.z() = z < 0.0 ? params_.descent_speed_mps : 0.0;
  return r;
}

}  // namespace tf::control
