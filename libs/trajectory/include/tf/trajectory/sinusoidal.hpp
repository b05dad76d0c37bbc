#pragma once
// Trajectories whose every coordinate is offset + rate * t + amplitude * cos(w t + phase).
// That family covers the thesis figure-8s (Ch. 4 4.6.4, Ch. 5 5.6.3) and the
// elliptical helix (Ch. 4 4.6.3), with exact analytic derivatives to any order.
#include <array>

#include <Eigen/Core>

#include "tf/trajectory/trajectory.hpp"

namespace tf::trajectory {

/// q(t) = offset + rate t + amplitude cos(angular_frequency t + phase).
struct SinusoidalAxis {
  double offset = 0.0;
  double rate = 0.0;                   ///< per second
  double amplitude = 0.0;
  double angular_frequency_radps = 0.0;
  double phase_rad = 0.0;

  /// k-th time derivative at t (k >= 0).
  double derivative(int k, double t_s) const;
};

struct SinusoidalParams {
  std::array<SinusoidalAxis, 3> position_ned_m{};  ///< x (north), y (east), z (down)
  SinusoidalAxis yaw_rad{};
  double duration_s = kOpenEnded;        ///< > 0, may be +infinity

  void validate() const;
};

class SinusoidalTrajectory final : public Trajectory {
 public:
  explicit SinusoidalTrajectory(const SinusoidalParams& params);
  ReferencePoint sample(double t_s) const override;
  double duration_s() const override { return params_.duration_s; }
  const SinusoidalParams& params() const { return params_; }

 private:
  ReferencePoint sample_unclamped(double t_s) const;
  SinusoidalParams params_;
};

/// Thesis Ch. 4 (4.6.4): p_ref = [8 cos(0.35 t), 8 sin(0.7 t), -4], yaw 0. t is the
/// time since the maneuver started (the thesis starts it at 10 s after take-off).
SinusoidalTrajectory make_thesis_ch4_figure_eight(double duration_s = kOpenEnded);
/// Thesis Ch. 5 (5.6.3): p_d = [cos(0.5 t), sin(t), -5], yaw 0.
SinusoidalTrajectory make_thesis_ch5_figure_eight(double duration_s = kOpenEnded);
/// Thesis Ch. 4 (4.6.3): p_ref = [t, sin(pi t / 7), -4 - cos(pi t / 7)],
/// yaw sin(0.3 t). Starts at [0, 0, -5] (the thesis's start point).
SinusoidalTrajectory make_thesis_elliptical_helix(double duration_s = kOpenEnded);

}  // namespace tf::trajectory
