#pragma once
// Attitude-only flip, thesis 4.6.2: R_d(t) = exp(rate t hat(axis)) (thesis rate 4 pi
// rad/s about e_y, i.e. one full turn in 0.5 s), position loop off.
#include <optional>

#include <Eigen/Core>

#include "tf/trajectory/trajectory.hpp"

namespace tf::trajectory {

struct FlipParams {
  /// Rotation axis in the body (= desired) frame, normalised on use; thesis e_y.
  Eigen::Vector3d axis_body = Eigen::Vector3d::UnitY();
  /// Constant rotation rate, rad/s, != 0. Thesis: 4 pi (the argument 4 pi t).
  double rotation_rate_radps = 4.0 * 3.14159265358979323846;
  /// Number of full turns (> 0); the duration is turns * 2 pi / |rate|.
  double turns = 1.0;
  /// Heading of the vehicle before the flip: R_d(t) = Rz(yaw) exp(rate t hat(axis)).
  double yaw_rad = 0.0;
  /// Point the flip is centred on (only reported in the position fields).
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  /// Collective thrust during the flip; unset: the controller's hover thrust.
  std::optional<double> thrust_N;

  void validate() const;
};

/// Samples are in ReferenceMode::kAttitude. The desired angular velocity is the
/// constant rate * axis (it steps from and back to zero at the ends, exactly as in the
/// thesis); after the last turn R_d is back at Rz(yaw) with zero rate.
class FlipTrajectory final : public Trajectory {
 public:
  explicit FlipTrajectory(const FlipParams& params);
  ReferencePoint sample(double t_s) const override;
  double duration_s() const override { return duration_s_; }

 private:
  FlipParams params_;
  Eigen::Matrix3d R_ned_from_start_;
  double duration_s_;
};

}  // namespace tf::trajectory
