#pragma once
// Fleet metrics over the vehicles' true tracks (issue 18): the minimum separation between
// any two vehicles over the run, and every pair that came closer than a declared radius
// (a near-miss). Pure: positions in, numbers out. The tracks share one time base (every
// vehicle of a fleet steps on the same control period from t = 0); a vehicle whose run
// ended earlier (fewer steps) is compared over the steps both have.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tf/core/json_text.hpp"

namespace tf::sim {

struct VehicleTrack {
  std::uint32_t vehicle_id = 0;
  std::vector<double> time_s;                  ///< one per step
  std::vector<Eigen::Vector3d> position_ned_m;  ///< true position, same length as time_s
};

/// Two vehicles' closest approach.
struct PairApproach {
  std::uint32_t vehicle_a = 0, vehicle_b = 0;  ///< vehicle_a < vehicle_b
  double distance_m = 0.0;                     ///< smallest separation over the shared steps
  double time_s = 0.0;                         ///< when (first step at that distance)
  /// Steps during which they were closer than the radius (near-misses only).
  std::uint64_t steps_inside_radius = 0;
};

struct FleetMetrics {
  std::size_t vehicles = 0;
  double near_miss_radius_m = 0.0;
  /// The closest pair over the run; empty with fewer than two vehicles.
  std::optional<PairApproach> min_separation;
  /// Every pair closer than the radius at some step, by vehicle ids.
  std::vector<PairApproach> near_misses;
};

/// Throws std::invalid_argument if a track's lengths differ, ids repeat, a position is
/// not finite or the radius is negative or not finite.
FleetMetrics fleet_metrics(const std::vector<VehicleTrack>& tracks, double near_miss_radius_m);

/// Lines for the run summary: "fleet: N vehicles, minimum separation D m (vehicles a and
/// b at t = T s); near-misses (< R m): none" and one line per near-miss.
std::string format_fleet_metrics(const FleetMetrics& m);
/// {"vehicles","near_miss_radius_m","min_separation":{"vehicles":[a,b],"distance_m",
/// "time_s"} or null,"near_misses":[{"vehicles":[a,b],"distance_m","time_s",
/// "steps_inside_radius"}]}.
core::Json fleet_metrics_json(const FleetMetrics& m);

}  // namespace tf::sim
