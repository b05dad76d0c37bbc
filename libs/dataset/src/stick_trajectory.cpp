#include "tf/dataset/stick_trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "tf/params/checks.hpp"

namespace tf::dataset {

void StickPilotParams::validate() const {
  const std::string p = "StickPilotParams.";
  params::require_open_closed(p + "duration_s", duration_s, 0.0, 1e6);
  for (int i = 0; i < 3; ++i)
    if (!(box_min_ned_m[i] < box_max_ned_m[i]) || !std::isfinite(box_min_ned_m[i]) || !std::isfinite(box_max_ned_m[i]))
      params::fail_range(p + "box_min_ned_m/box_max_ned_m", "finite with min < max on every axis", box_min_ned_m[i]);
  if (box_max_ned_m.z() > 0.0) params::fail_range(p + "box_max_ned_m.z", "<= 0 (above the ground)", box_max_ned_m.z());
  params::require_closed(p + "min_altitude_m", min_altitude_m, 0.0, -box_min_ned_m.z());
  params::require_open_closed(p + "max_speed_mps", max_speed_mps, 0.0, 50.0);
  params::require_open_closed(p + "max_climb_mps", max_climb_mps, 0.0, 20.0);
  params::require_open_closed(p + "max_descent_mps", max_descent_mps, 0.0, 20.0);
  params::require_open_closed(p + "max_acceleration_mps2", max_acceleration_mps2, 0.0, 50.0);
  params::require_open_closed(p + "max_vertical_acceleration_mps2", max_vertical_acceleration_mps2, 0.0, 50.0);
  params::require_open_closed(p + "max_jerk_mps3", max_jerk_mps3, 0.0, 1000.0);
  params::require_open_closed(p + "velocity_gain_per_s", velocity_gain_per_s, 0.0, 50.0);
  params::require_closed(p + "max_yaw_rate_radps", max_yaw_rate_radps, 0.0, 10.0);
  params::require_open_closed(p + "max_yaw_acceleration_radps2", max_yaw_acceleration_radps2, 0.0, 100.0);
  params::require_open_closed(p + "hold_min_s", hold_min_s, 0.0, 60.0);
  params::require_closed(p + "hold_max_s", hold_max_s, hold_min_s, 600.0);
  params::require_closed(p + "release_probability", release_probability, 0.0, 1.0);
  params::require_closed(p + "min_speed_fraction", min_speed_fraction, 0.0, 1.0);
  params::require_closed(p + "yaw_probability", yaw_probability, 0.0, 1.0);
}

namespace {

Eigen::Vector3d clamp_norm(const Eigen::Vector3d& x, double max) {
  const double n = x.norm();
  return n > max ? Eigen::Vector3d(x * (max / n)) : x;
}

/// Horizontal part limited by `h`, vertical by `v`.
Eigen::Vector3d clamp_split(const Eigen::Vector3d& x, double h, double v) {
  Eigen::Vector3d out = clamp_norm(Eigen::Vector3d(x.x(), x.y(), 0.0), h);
  out.z() = std::clamp(x.z(), -v, v);
  return out;
}

}  // namespace

StickTrajectory::StickTrajectory(const StickPilotParams& P) {
  P.validate();
  std::mt19937_64 rng(P.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::Vector3d lo = P.box_min_ned_m;
  Eigen::Vector3d hi = P.box_max_ned_m;
  hi.z() = std::min(hi.z(), -P.min_altitude_m);
  const Eigen::Vector3d centre = 0.5 * (lo + hi);

  Step s{};
  for (int i = 0; i < 3; ++i) s.p[i] = lo[i] + (0.25 + 0.5 * unit(rng)) * (hi[i] - lo[i]);
  s.v.setZero();
  s.a.setZero();
  s.j.setZero();
  s.yaw = s.yaw_rate = s.yaw_acc = 0.0;
  start_.position_ned_m = s.p;
  start_.yaw_rad = 0.0;

  Eigen::Vector3d v_sp = Eigen::Vector3d::Zero();
  double yaw_rate_sp = 0.0;
  double hold_left_s = 0.0;
  // A new stick deflection; `towards` (if nonzero) is the horizontal direction the
  // pilot turns to at a wall (within +-60 deg of it).
  auto draw = [&](const Eigen::Vector3d& towards) {
    hold_left_s = P.hold_min_s + (P.hold_max_s - P.hold_min_s) * unit(rng);
    const bool turn_back = towards.squaredNorm() > 0.0;
    if (!turn_back && unit(rng) < P.release_probability) {
      v_sp.setZero();
      yaw_rate_sp = 0.0;
      return;
    }
    double heading = 2.0 * std::numbers::pi * unit(rng);
    if (turn_back) heading = std::atan2(towards.y(), towards.x()) + (unit(rng) - 0.5) * (2.0 * std::numbers::pi / 3.0);
    const double speed = P.max_speed_mps * (P.min_speed_fraction + (1.0 - P.min_speed_fraction) * unit(rng));
    v_sp.x() = speed * std::cos(heading);
    v_sp.y() = speed * std::sin(heading);
    // Throttle stick: climb (negative down) or descent, or held at centre half the time.
    const double z = unit(rng);
    v_sp.z() = z < 0.25 ? -P.max_climb_mps * unit(rng) : z < 0.5 ? P.max_descent_mps * unit(rng) : 0.0;
    yaw_rate_sp = unit(rng) < P.yaw_probability ? P.max_yaw_rate_radps * (2.0 * unit(rng) - 1.0) : 0.0;
  };
  draw(Eigen::Vector3d::Zero());

  const double dt = kStepS;
  const auto n = static_cast<std::size_t>(std::ceil(P.duration_s / dt));
  steps_.reserve(n + 1);
  for (std::size_t k = 0; k < n; ++k) {
    hold_left_s -= dt;
    if (hold_left_s <= 0.0) draw(Eigen::Vector3d::Zero());
    // Walls: the stopping point of each axis at its acceleration limit (+10 %); a
    // deflection that would carry the vehicle out of the box is replaced.
    std::array<bool, 3> out{};
    for (int i = 0; i < 3; ++i) {
      const double a_lim = i < 2 ? P.max_acceleration_mps2 : P.max_vertical_acceleration_mps2;
      const double stop = s.p[i] + 1.1 * s.v[i] * std::abs(s.v[i]) / (2.0 * a_lim);
      out[static_cast<std::size_t>(i)] = (stop > hi[i] && v_sp[i] >= 0.0) || (stop < lo[i] && v_sp[i] <= 0.0);
    }
    if (out[0] || out[1]) {
      Eigen::Vector3d horizontal = centre - s.p;
      horizontal.z() = 0.0;
      draw(horizontal.squaredNorm() > 1e-6 ? horizontal : Eigen::Vector3d(1.0, 0.0, 0.0));
      for (int i = 0; i < 2; ++i)  // a turn within +-60 deg may still point out on one axis
        if ((s.p[i] > centre[i]) == (v_sp[i] > 0.0) && out[static_cast<std::size_t>(i)]) v_sp[i] = -v_sp[i];
    }
    if (out[2] || ((v_sp.z() > 0.0 && s.p.z() + 0.5 > hi.z()) || (v_sp.z() < 0.0 && s.p.z() - 0.5 < lo.z())))
      v_sp.z() = s.p.z() > centre.z() ? -P.max_climb_mps * (0.3 + 0.7 * unit(rng)) : P.max_descent_mps * (0.3 + 0.7 * unit(rng));
    // PX4-like velocity loop: acceleration demand, reached at bounded jerk.
    const Eigen::Vector3d a_demand =
        clamp_split(P.velocity_gain_per_s * (v_sp - s.v), P.max_acceleration_mps2, P.max_vertical_acceleration_mps2);
    s.j = clamp_norm((a_demand - s.a) / dt, P.max_jerk_mps3);
    const double yaw_acc = std::clamp((yaw_rate_sp - s.yaw_rate) / dt, -P.max_yaw_acceleration_radps2,
                                      P.max_yaw_acceleration_radps2);
    s.yaw_acc = yaw_acc;
    steps_.push_back(s);
    // Exact integration with constant jerk (and constant yaw acceleration) over the step.
    Step next = s;
    next.p = s.p + s.v * dt + s.a * (dt * dt / 2.0) + s.j * (dt * dt * dt / 6.0);
    next.v = s.v + s.a * dt + s.j * (dt * dt / 2.0);
    next.a = s.a + s.j * dt;
    next.yaw = s.yaw + s.yaw_rate * dt + yaw_acc * (dt * dt / 2.0);
    next.yaw_rate = s.yaw_rate + yaw_acc * dt;
    s = next;
    peak_speed_mps_ = std::max(peak_speed_mps_, s.v.norm());
    peak_acceleration_mps2_ = std::max(peak_acceleration_mps2_, s.a.norm());
  }
  s.j.setZero();
  s.yaw_acc = 0.0;
  steps_.push_back(s);
}

trajectory::ReferencePoint StickTrajectory::sample(double t_s) const {
  const double t = std::clamp(t_s, 0.0, duration_s());
  const auto k = std::min(static_cast<std::size_t>(t / kStepS), steps_.size() - 1);
  const Step& s = steps_[k];
  const double tau = t - static_cast<double>(k) * kStepS;
  trajectory::ReferencePoint r;
  r.position_ned_m = s.p + s.v * tau + s.a * (tau * tau / 2.0) + s.j * (tau * tau * tau / 6.0);
  r.velocity_ned_mps = s.v + s.a * tau + s.j * (tau * tau / 2.0);
  r.acceleration_ned_mps2 = s.a + s.j * tau;
  r.jerk_ned_mps3 = s.j;
  r.yaw_rad = s.yaw + s.yaw_rate * tau + s.yaw_acc * (tau * tau / 2.0);
  r.yaw_rate_radps = s.yaw_rate + s.yaw_acc * tau;
  r.yaw_acceleration_radps2 = s.yaw_acc;
  return r;
}

}  // namespace tf::dataset
