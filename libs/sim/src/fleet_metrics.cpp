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

FleetSeparation::FleetSeparation(std::vector<std::uint32_t> vehicle_ids, double near_miss_radius_m)
    : ids_(std::move(vehicle_ids)), radius_m_(near_miss_radius_m), ends_at_(ids_.size()) {
  if (!(near_miss_radius_m >= 0.0) || !std::isfinite(near_miss_radius_m))
    throw std::invalid_argument("fleet metrics: near_miss_radius_m must be finite and >= 0");
  std::set<std::uint32_t> seen;
  for (const auto id : ids_)
    if (!seen.insert(id).second)
      throw std::invalid_argument("fleet metrics: vehicle " + std::to_string(id) + " listed twice");
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    for (std::size_t j = i + 1; j < ids_.size(); ++j) {
      Pair p;
      p.approach.vehicle_a = std::min(ids_[i], ids_[j]);
      p.approach.vehicle_b = std::max(ids_[i], ids_[j]);
      pairs_.push_back(p);
    }
  }
}

void FleetSeparation::compare(std::vector<Pair>& pairs, std::size_t n, std::uint64_t step,
                              const std::vector<Sample>& s, double radius_m) {
  std::size_t index = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j, ++index) {
      if (!s[i].present || !s[j].present) continue;
      Pair& p = pairs[index];
      const double d = (s[i].position_ned_m - s[j].position_ned_m).norm();
      // The earliest step at the smallest distance, whatever order the steps came in.
      if (!p.compared || d < p.approach.distance_m || (d == p.approach.distance_m && step < p.step)) {
        p.approach.distance_m = d;
        p.approach.time_s = s[i].time_s;
        p.step = step;
      }
      p.compared = true;
      if (d < radius_m) ++p.approach.steps_inside_radius;
    }
  }
}

bool FleetSeparation::complete(std::uint64_t step, const Pending& p) const {
  for (std::size_t v = 0; v < ids_.size(); ++v)
    if (!p.samples[v].present && !(ends_at_[v] && step >= *ends_at_[v])) return false;
  return true;
}

void FleetSeparation::settle(std::map<std::uint64_t, Pending>::iterator it) {
  compare(pairs_, ids_.size(), it->first, it->second.samples, radius_m_);
  pending_.erase(it);
}

void FleetSeparation::add(std::size_t vehicle, std::uint64_t step, double time_s,
                          const Eigen::Vector3d& position_ned_m) {
  if (vehicle >= ids_.size()) throw std::invalid_argument("fleet metrics: no vehicle #" + std::to_string(vehicle));
  if (ends_at_[vehicle] && step >= *ends_at_[vehicle]) return;
  if (!position_ned_m.allFinite()) {
    // Its track ends here: drop what it sent of later steps, and settle the steps that
    // waited for it.
    ends_at_[vehicle] = step;
    for (auto it = pending_.lower_bound(step); it != pending_.end();) {
      Sample& mine = it->second.samples[vehicle];
      if (mine.present) {
        mine.present = false;
        --it->second.count;
      }
      const auto next = std::next(it);
      if (complete(it->first, it->second)) settle(it);
      it = next;
    }
    return;
  }
  auto it = pending_.try_emplace(step).first;
  Pending& p = it->second;
  if (p.samples.empty()) p.samples.resize(ids_.size());
  Sample& s = p.samples[vehicle];
  if (!s.present) ++p.count;
  s = {time_s, position_ned_m, true};
  if (complete(step, p)) settle(it);
}

FleetMetrics FleetSeparation::metrics() const {
  std::vector<Pair> pairs = pairs_;
  for (const auto& [step, p] : pending_) compare(pairs, ids_.size(), step, p.samples, radius_m_);
  FleetMetrics m;
  m.vehicles = ids_.size();
  m.near_miss_radius_m = radius_m_;
  for (const auto& p : pairs) {
    if (!p.compared) continue;  // no shared step
    if (!m.min_separation || p.approach.distance_m < m.min_separation->distance_m) m.min_separation = p.approach;
    if (p.approach.steps_inside_radius > 0) m.near_misses.push_back(p.approach);
  }
  std::sort(m.near_misses.begin(), m.near_misses.end(), [](const PairApproach& a, const PairApproach& b) {
    return std::pair(a.vehicle_a, a.vehicle_b) < std::pair(b.vehicle_a, b.vehicle_b);
  });
  return m;
}

FleetMetrics fleet_metrics(const std::vector<VehicleTrack>& tracks, double near_miss_radius_m) {
  std::vector<std::uint32_t> ids;
  for (const auto& t : tracks) ids.push_back(t.vehicle_id);
  FleetSeparation separation(ids, near_miss_radius_m);
  std::size_t longest = 0;
  for (const auto& t : tracks) {
    check_track(t);
    longest = std::max(longest, t.time_s.size());
  }
  // Step by step, as a distributed fleet's states arrive.
  for (std::size_t k = 0; k < longest; ++k)
    for (std::size_t v = 0; v < tracks.size(); ++v)
      if (k < tracks[v].time_s.size()) separation.add(v, k, tracks[v].time_s[k], tracks[v].position_ned_m[k]);
  return separation.metrics();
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
