// offset + rate t + amplitude cos(w t + phase) per coordinate, with exact derivatives.
#include "tf/trajectory/sinusoidal.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tf::trajectory {
namespace {

constexpr double kPi = 3.14159265358979323846;

void validate_axis(const SinusoidalAxis& a, const std::string& name) {
  if (!std::isfinite(a.offset) || !std::isfinite(a.rate) || !std::isfinite(a.amplitude) ||
      !std::isfinite(a.angular_frequency_radps) || !std::isfinite(a.phase_rad)) {
    throw std::invalid_argument("SinusoidalParams." + name + ": every coefficient must be finite");
  }
}

}  // namespace

double SinusoidalAxis::derivative(int k, double t_s) const {
  // d^k/dt^k cos(w t + phi) = w^k cos(w t + phi + k pi / 2).
  const double angle = angular_frequency_radps * t_s + phase_rad;
  const double periodic =
      amplitude * std::pow(angular_frequency_radps, k) * std::cos(angle + 0.5 * kPi * k);
  switch (k) {
    case 0: return offset + rate * t_s + periodic;
    case 1: return rate + periodic;
    default: return periodic;
  }
}

void SinusoidalParams::validate() const {
  validate_axis(position_ned_m[0], "position_ned_m[0] (x)");
  validate_axis(position_ned_m[1], "position_ned_m[1] (y)");
  validate_axis(position_ned_m[2], "position_ned_m[2] (z)");
  validate_axis(yaw_rad, "yaw_rad");
  if (!(duration_s > 0.0)) {
    throw std::invalid_argument("SinusoidalParams.duration_s must be > 0 (may be +infinity)");
  }
}

SinusoidalTrajectory::SinusoidalTrajectory(const SinusoidalParams& params) : params_(params) {
  params_.validate();
}

ReferencePoint SinusoidalTrajectory::sample(double t_s) const {
  // Analytic trajectories keep following their formula after duration_s (it is the
  // nominal length used for sequencing), so a blend out of them stays smooth.
  return sample_unclamped(t_s < 0.0 ? 0.0 : t_s);
}

ReferencePoint SinusoidalTrajectory::sample_unclamped(double t_s) const {
  ReferencePoint ref;
  for (int k = 0; k < kPositionDerivatives; ++k) {
    Eigen::Vector3d& d = ref.position_derivative(k);
    for (int i = 0; i < 3; ++i) {
      d(i) = params_.position_ned_m[static_cast<std::size_t>(i)].derivative(k, t_s);
    }
  }
  for (int k = 0; k < kYawDerivatives; ++k) {
    ref.yaw_derivative(k) = params_.yaw_rad.derivative(k, t_s);
  }
  return ref;
}

SinusoidalTrajectory make_thesis_ch4_figure_eight(double duration_s) {
  SinusoidalParams p;
  p.position_ned_m[0] = {0.0, 0.0, 8.0, 0.35, 0.0};         // 8 cos(0.35 t)
  p.position_ned_m[1] = {0.0, 0.0, 8.0, 0.7, -0.5 * kPi};   // 8 sin(0.7 t)
  p.position_ned_m[2] = {-4.0, 0.0, 0.0, 0.0, 0.0};         // -4
  p.duration_s = duration_s;
  return SinusoidalTrajectory(p);
}

SinusoidalTrajectory make_thesis_ch5_figure_eight(double duration_s) {
  SinusoidalParams p;
  p.position_ned_m[0] = {0.0, 0.0, 1.0, 0.5, 0.0};          // cos(0.5 t)
  p.position_ned_m[1] = {0.0, 0.0, 1.0, 1.0, -0.5 * kPi};   // sin(t)
  p.position_ned_m[2] = {-5.0, 0.0, 0.0, 0.0, 0.0};         // -5
  p.duration_s = duration_s;
  return SinusoidalTrajectory(p);
}

SinusoidalTrajectory make_thesis_elliptical_helix(double duration_s) {
  SinusoidalParams p;
  const double w = kPi / 7.0;
  p.position_ned_m[0] = {0.0, 1.0, 0.0, 0.0, 0.0};          // t
  p.position_ned_m[1] = {0.0, 0.0, 1.0, w, -0.5 * kPi};     // sin(pi t / 7)
  p.position_ned_m[2] = {-4.0, 0.0, -1.0, w, 0.0};          // -4 - cos(pi t / 7)
  p.yaw_rad = {0.0, 0.0, 1.0, 0.3, -0.5 * kPi};             // sin(0.3 t)
  p.duration_s = duration_s;
  return SinusoidalTrajectory(p);
}

}  // namespace tf::trajectory
