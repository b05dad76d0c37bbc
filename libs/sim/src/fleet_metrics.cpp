#include "tf/sim/fleet_metrics.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace tf::sim {
namespace {

void check_track(const VehicleTrack& t) {
  if (t.time_s.size() != t.position_ned_m.size())
    throw std::invalid_argument("fleet metrics: vehicle " + std::to_string(t.vehicle_id) + " has " +
                                std::to_string(t.time_s.size()) + " times but " +
                                std::to_string(t.position_ned_m.size()) + " positions");
  for (const auto& p : t.position_ned_m)
    if (!p.allFinite())
      throw std::invalid_argument("fleet metrics: vehicle " + std::to_string(t.vehicle_id) +
                                  " has a position that is not finite");
}

PairApproach approach(const VehicleTrack& a, const VehicleTrack& b, double radius_m) {
  PairApproach p;
  p.vehicle_a = std::min(a.vehicle_id, b.vehicle_id);
  p.vehicle_b = std::max(a.vehicle_id, b.vehicle_id);
  p.distance_m = std::numeric_limits<double>::infinity();
  const std::size_t n = std::min(a.time_s.size(), b.time_s.size());
  for (std::size_t k = 0; k < n; ++k) {
    const double d = (a.position_ned_m[k] - b.position_ned_m[k]).norm();
    if (d < p.distance_m) {
      p.distance_m = d;
      p.time_s = a.time_s[k];
    }
    if (d < radius_m) ++p.steps_inside_radius;
  }
  return p;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

std::string describe(const PairApproach& p) {
  return fixed(p.distance_m, 3) + " m (vehicles " + std::to_string(p.vehicle_a) + " and " +
         std::to_string(p.vehicle_b) + " at t = " + fixed(p.time_s, 2) + " s)";
}

core::Json pair_json(const PairApproach& p) {
  return {{"vehicles", {p.vehicle_a, p.vehicle_b}}, {"distance_m", p.distance_m}, {"time_s", p.time_s}};
}

}  // namespace

FleetMetrics fleet_metrics(const std::vector<VehicleTrack>& tracks, double near_miss_radius_m) {
  if (!(near_miss_radius_m >= 0.0) || !std::isfinite(near_miss_radius_m))
    throw std::invalid_argument("fleet metrics: near_miss_radius_m must be finite and >= 0");
  std::set<std::uint32_t> ids;
  for (const auto& t : tracks) {
    check_track(t);
    if (!ids.insert(t.vehicle_id).second)
      throw std::invalid_argument("fleet metrics: vehicle " + std::to_string(t.vehicle_id) + " listed twice");
  }
  FleetMetrics m;
  m.vehicles = tracks.size();
  m.near_miss_radius_m = near_miss_radius_m;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks.size(); ++j) {
      const PairApproach p = approach(tracks[i], tracks[j], near_miss_radius_m);
      if (!std::isfinite(p.distance_m)) continue;  // no shared step
      if (!m.min_separation || p.distance_m < m.min_separation->distance_m) m.min_separation = p;
      if (p.steps_inside_radius > 0) m.near_misses.push_back(p);
    }
  }
  std::sort(m.near_misses.begin(), m.near_misses.end(), [](const PairApproach& a, const PairApproach& b) {
    return std::pair(a.vehicle_a, a.vehicle_b) < std::pair(b.vehicle_a, b.vehicle_b);
  });
  return m;
}

std::string format_fleet_metrics(const FleetMetrics& m) {
  std::string out = "fleet: " + std::to_string(m.vehicles) + " vehicles, minimum separation " +
                    (m.min_separation ? describe(*m.min_separation) : std::string("n/a (fewer than two vehicles)")) +
                    "\nnear-misses (closer than " + fixed(m.near_miss_radius_m, 2) + " m): " +
                    (m.near_misses.empty() ? "none" : std::to_string(m.near_misses.size())) + "\n";
  for (const auto& p : m.near_misses)
    out += "  near-miss: closest " + describe(p) + ", " + std::to_string(p.steps_inside_radius) +
           " steps inside the radius\n";
  return out;
}

core::Json fleet_metrics_json(const FleetMetrics& m) {
  core::Json misses = core::Json::array();
  for (const auto& p : m.near_misses) {
    core::Json j = pair_json(p);
    j["steps_inside_radius"] = p.steps_inside_radius;
    misses.push_back(j);
  }
  return {{"vehicles", m.vehicles},
          {"near_miss_radius_m", m.near_miss_radius_m},
          {"min_separation", m.min_separation ? pair_json(*m.min_separation) : core::Json(nullptr)},
          {"near_misses", misses}};
}

}  // namespace tf::sim
