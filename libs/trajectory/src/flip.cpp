// Attitude-only flip, thesis 4.6.2.
#include "tf/trajectory/flip.hpp"

#include <cmath>
#include <stdexcept>

#include "tf/math/so3.hpp"

namespace tf::trajectory {
namespace {
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
}

void FlipParams::validate() const {
  if (!axis_body.allFinite() || !(axis_body.norm() > 1e-9)) {
    throw std::invalid_argument("FlipParams.axis_body must be a finite non-zero vector");
  }
  if (!std::isfinite(rotation_rate_radps) || rotation_rate_radps == 0.0) {
    throw std::invalid_argument("FlipParams.rotation_rate_radps must be finite and != 0");
  }
  if (!(turns > 0.0) || !std::isfinite(turns)) {
    throw std::invalid_argument("FlipParams.turns must be finite and > 0");
  }
  if (!std::isfinite(yaw_rad) || !position_ned_m.allFinite()) {
    throw std::invalid_argument("FlipParams.yaw_rad/position_ned_m must be finite");
  }
  if (thrust_N.has_value() && !(*thrust_N >= 0.0)) {
    throw std::invalid_argument("FlipParams.thrust_N must be >= 0 when set");
  }
}

FlipTrajectory::FlipTrajectory(const FlipParams& params) : params_(params) {
  params_.validate();
  params_.axis_body.normalize();
  R_ned_from_start_ = Eigen::AngleAxisd(params_.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  duration_s_ = params_.turns * kTwoPi / std::abs(params_.rotation_rate_radps);
}

ReferencePoint FlipTrajectory::sample(double t_s) const {
  ReferencePoint ref;
  ref.mode = ReferenceMode::kAttitude;
  ref.position_ned_m = params_.position_ned_m;
  ref.yaw_rad = params_.yaw_rad;
  ref.attitude.thrust_N = params_.thrust_N;
  const bool active = t_s >= 0.0 && t_s < duration_s_;
  const double t = active ? t_s : (t_s < 0.0 ? 0.0 : duration_s_);
  // R_d(t) = R_0 exp(rate t hat(axis)) (thesis 4.6.2 writes it in Rodrigues form);
  // R_d' = R_d hat(rate axis), so the rate in the desired frame is rate * axis.
  ref.attitude.R_ned_from_desired =
      R_ned_from_start_ * math::so3_exp(params_.rotation_rate_radps * t * params_.axis_body);
  ref.attitude.angular_velocity_desired_radps =
      active ? Eigen::Vector3d(params_.rotation_rate_radps * params_.axis_body)
             : Eigen::Vector3d::Zero();
  ref.attitude.angular_acceleration_desired_radps2.setZero();
  return ref;
}

}  // namespace tf::trajectory
