#include "tf/dataset/pilot_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "tf/params/checks.hpp"

namespace tf::dataset {

void PilotTrajectoryParams::validate() const {
  params::require_open_closed("PilotTrajectoryParams.duration_s", duration_s, 0.0, 1e6);
  for (int i = 0; i < 3; ++i) {
    if (!(box_min_ned_m[i] < box_max_ned_m[i]) || !std::isfinite(box_min_ned_m[i]) || !std::isfinite(box_max_ned_m[i]))
      params::fail_range("PilotTrajectoryParams.box_min_ned_m/box_max_ned_m", "finite with min < max on every axis",
                         box_min_ned_m[i]);
  }
  if (box_max_ned_m.z() > 0.0)
    params::fail_range("PilotTrajectoryParams.box_max_ned_m.z", "<= 0 (above the ground)", box_max_ned_m.z());
  params::require_open_closed("PilotTrajectoryParams.max_speed_mps", max_speed_mps, 0.0, 50.0);
  params::require_open_closed("PilotTrajectoryParams.max_acceleration_mps2", max_acceleration_mps2, 0.0, 50.0);
  params::require_open_closed("PilotTrajectoryParams.min_leg_m", min_leg_m, 0.0, 1e4);
  params::require_closed("PilotTrajectoryParams.max_leg_m", max_leg_m, min_leg_m, 1e4);
  params::require_open_closed("PilotTrajectoryParams.min_speed_fraction", min_speed_fraction, 0.0, 1.0);
  params::require_closed("PilotTrajectoryParams.max_yaw_step_rad", max_yaw_step_rad, 0.0, 2.0 * std::numbers::pi);
  params::require_int("PilotTrajectoryParams.waypoints_per_chunk", waypoints_per_chunk, 2, 64);
  params::require_closed("PilotTrajectoryParams.pause_max_s", pause_max_s, 0.0, 60.0);
  params::require_closed("PilotTrajectoryParams.box_margin_m", box_margin_m, 0.0, 1e4);
  params::require_closed("PilotTrajectoryParams.min_altitude_m", min_altitude_m, 0.0, -box_max_ned_m.z());
}

namespace {

struct Peaks {
  double speed_mps = 0.0;
  double acceleration_mps2 = 0.0;
  bool inside = true;  ///< within the box plus margin and above the minimum altitude
};

Peaks sampled_peaks(const trajectory::Trajectory& t, const PilotTrajectoryParams& p) {
  Peaks peaks;
  const Eigen::Vector3d lo = p.box_min_ned_m.array() - p.box_margin_m;
  Eigen::Vector3d hi = p.box_max_ned_m.array() + p.box_margin_m;
  hi.z() = std::min(hi.z(), -p.min_altitude_m);
  for (double s = 0.0; s <= t.duration_s(); s += 0.01) {
    const auto r = t.sample(s);
    peaks.speed_mps = std::max(peaks.speed_mps, r.velocity_ned_mps.norm());
    peaks.acceleration_mps2 = std::max(peaks.acceleration_mps2, r.acceleration_ned_mps2.norm());
    if ((r.position_ned_m.array() < lo.array()).any() || (r.position_ned_m.array() > hi.array()).any())
      peaks.inside = false;
  }
  return peaks;
}

/// A point at distance in [min_leg, max_leg] from `from` in a uniform random direction,
/// kept in the box (a few redraws, then clamping: a pilot turns back at the walls).
Eigen::Vector3d next_point(const Eigen::Vector3d& from, const PilotTrajectoryParams& p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> leg(p.min_leg_m, p.max_leg_m);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Eigen::Vector3d candidate = from;
  // Directions are drawn in proportion to the box's shape, so a flat near-ground box gets
  // mostly horizontal legs.
  const Eigen::Vector3d extent = p.box_max_ned_m - p.box_min_ned_m;
  const Eigen::Vector3d shape = extent / extent.maxCoeff();
  for (int attempt = 0; attempt < 20; ++attempt) {
    const Eigen::Vector3d dir(shape.x() * gauss(rng), shape.y() * gauss(rng), shape.z() * gauss(rng));
    if (dir.norm() < 1e-9) continue;
    candidate = from + leg(rng) * dir.normalized();
    if ((candidate.array() >= p.box_min_ned_m.array()).all() && (candidate.array() <= p.box_max_ned_m.array()).all())
      return candidate;
  }
  return candidate.cwiseMax(p.box_min_ned_m).cwiseMin(p.box_max_ned_m);
}

}  // namespace

PilotTrajectory::PilotTrajectory(const PilotTrajectoryParams& params) {
  params.validate();
  std::mt19937_64 rng(params.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> yaw_step(-params.max_yaw_step_rad, params.max_yaw_step_rad);

  trajectory::Waypoint current;
  for (int i = 0; i < 3; ++i)
    current.position_ned_m[i] = params.box_min_ned_m[i] + unit(rng) * (params.box_max_ned_m[i] - params.box_min_ned_m[i]);
  current.yaw_rad = 0.0;
  start_ = current;
  start_s_.push_back(0.0);

  while (start_s_.back() < params.duration_s) {
    std::shared_ptr<const trajectory::MinimumSnapTrajectory> piece;
    trajectory::MinimumSnapParams snap;
    for (int draw = 0; draw < 200 && !piece; ++draw) {
      snap = trajectory::MinimumSnapParams{};
      snap.waypoints.push_back(current);
      std::vector<double> durations;
      for (std::uint32_t i = 1; i < params.waypoints_per_chunk; ++i) {
        trajectory::Waypoint w;
        w.position_ned_m = next_point(snap.waypoints.back().position_ned_m, params, rng);
        w.yaw_rad = snap.waypoints.back().yaw_rad + yaw_step(rng);
        const double speed = params.max_speed_mps / 2.2 *
                             (params.min_speed_fraction + (1.0 - params.min_speed_fraction) * unit(rng));
        const double leg_m = (w.position_ned_m - snap.waypoints.back().position_ned_m).norm();
        // Yaw no faster than 1.5 rad/s on average: a pilot's yaw stick, not a flip.
        durations.push_back(std::max({leg_m / speed, std::abs(w.yaw_rad - snap.waypoints.back().yaw_rad) / 1.5, 0.5}));
        snap.waypoints.push_back(w);
      }
      // Stretch time until the sampled peaks respect the limits: v scales with 1/s, a with 1/s^2.
      for (int iteration = 0; iteration < 8; ++iteration) {
        snap.segment_durations_s = durations;
        std::shared_ptr<const trajectory::MinimumSnapTrajectory> candidate;
        try {
          candidate = std::make_shared<const trajectory::MinimumSnapTrajectory>(snap);
        } catch (const std::invalid_argument&) {
          break;  // degenerate draw (e.g. two waypoints clamped onto one): draw again
        }
        const Peaks peaks = sampled_peaks(*candidate, params);
        if (!peaks.inside) break;  // overshoots the box or the ground: draw new waypoints
        const double stretch = std::max({1.0, peaks.speed_mps / params.max_speed_mps,
                                         std::sqrt(peaks.acceleration_mps2 / params.max_acceleration_mps2)});
        if (stretch <= 1.0) {
          piece = candidate;
          break;
        }
        for (double& d : durations) d *= stretch * 1.01;
      }
    }
    if (!piece)
      throw std::invalid_argument(
          "PilotTrajectoryParams: no chunk inside the box (plus box_margin_m, above min_altitude_m) in 200 draws; "
          "enlarge the box or the margin, or shorten max_leg_m");
    const Peaks peaks = sampled_peaks(*piece, params);
    peak_speed_mps_ = std::max(peak_speed_mps_, peaks.speed_mps);
    peak_acceleration_mps2_ = std::max(peak_acceleration_mps2_, peaks.acceleration_mps2);
    pieces_.push_back(Piece{piece, {}});
    start_s_.push_back(start_s_.back() + piece->duration_s());
    current = snap.waypoints.back();
    const double pause_s = params.pause_max_s * unit(rng);
    if (pause_s > 0.0) {
      pieces_.push_back(Piece{nullptr, current});
      start_s_.push_back(start_s_.back() + pause_s);
    }
  }
}

trajectory::ReferencePoint PilotTrajectory::sample(double t_s) const {
  const double t = std::clamp(t_s, 0.0, start_s_.back());
  // The last piece whose start is <= t.
  auto it = std::upper_bound(start_s_.begin(), start_s_.end() - 1, t);
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - start_s_.begin()) - 1));
  const Piece& piece = pieces_[std::min(i, pieces_.size() - 1)];
  if (piece.snap) return piece.snap->sample(t - start_s_[i]);
  trajectory::ReferencePoint hold;
  hold.position_ned_m = piece.hold.position_ned_m;
  hold.yaw_rad = piece.hold.yaw_rad;
  return hold;
}

}  // namespace tf::dataset
