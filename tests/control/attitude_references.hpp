#pragma once
// Attitude-only reference trajectories used by the control tests.
#include <cmath>

#include "tf/math/so3.hpp"
#include "tf/trajectory/trajectory.hpp"

namespace tf::control::testing {

/// Constant desired attitude, zero rates.
class ConstantAttitude final : public trajectory::Trajectory {
 public:
  explicit ConstantAttitude(const Eigen::Matrix3d& R_d, const Eigen::Vector3d& position_ned_m = Eigen::Vector3d::Zero())
      : R_d_(R_d), position_(position_ned_m) {}
  trajectory::ReferencePoint sample(double /*t_s*/) const override {
    trajectory::ReferencePoint r;
    r.mode = trajectory::ReferenceMode::kAttitude;
    r.position_ned_m = position_;
    r.attitude.R_ned_from_desired = R_d_;
    return r;
  }
  double duration_s() const override { return trajectory::kOpenEnded; }

 private:
  Eigen::Matrix3d R_d_;
  Eigen::Vector3d position_;
};

/// R_d(t) = exp(th1(t) hat(a1)) exp(th2(t) hat(a2)) with sinusoidal angles: non-zero
/// desired angular velocity AND acceleration, all analytic:
///   w_D = R2^T a1 th1' + a2 th2',
///   w_D' = -th2' hat(a2) R2^T a1 th1' + R2^T a1 th1'' + a2 th2''.
class TumbleAttitude final : public trajectory::Trajectory {
 public:
  trajectory::ReferencePoint sample(double t) const override {
    const Eigen::Vector3d a1 = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d a2 = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
    const double th1 = 0.8 * std::sin(1.2 * t), th1d = 0.96 * std::cos(1.2 * t), th1dd = -1.152 * std::sin(1.2 * t);
    const double th2 = 0.5 * std::sin(0.9 * t + 0.3), th2d = 0.45 * std::cos(0.9 * t + 0.3),
                 th2dd = -0.405 * std::sin(0.9 * t + 0.3);
    const Eigen::Matrix3d R1 = math::so3_exp(th1 * a1);
    const Eigen::Matrix3d R2 = math::so3_exp(th2 * a2);
    trajectory::ReferencePoint r;
    r.mode = trajectory::ReferenceMode::kAttitude;
    r.attitude.R_ned_from_desired = R1 * R2;
    r.attitude.angular_velocity_desired_radps = R2.transpose() * a1 * th1d + a2 * th2d;
    r.attitude.angular_acceleration_desired_radps2 =
        -th2d * math::hat(a2) * R2.transpose() * a1 * th1d + R2.transpose() * a1 * th1dd + a2 * th2dd;
    return r;
  }
  double duration_s() const override { return trajectory::kOpenEnded; }
};

}  // namespace tf::control::testing
