#pragma once
// Fleet metrics over the vehicles' true tracks (issue 18): the minimum separation between
// any two vehicles over the run, and every pair that came closer than a declared radius
// (a near-miss). Pure: positions in, numbers out. The tracks share one time base (every
// vehicle of a fleet steps on the same control period from t = 0); a vehicle whose run
// ended earlier (fewer steps) is compared over the steps both have.
#include <cstdint>
#include <map>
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

/// The fleet metrics of states arriving one by one, in any order and from the vehicles
/// at different paces (the launcher of a distributed fleet): a step is compared once
/// every vehicle has sent it (or metrics() is asked), so memory holds only the steps some
/// vehicle has not sent yet. A pair's closest approach is its smallest distance, at the
/// earliest step with it, whatever the arrival order: the same numbers as fleet_metrics
/// over the complete tracks (which is this class fed track by track).
class FleetSeparation {
 public:
  /// Throws std::invalid_argument if ids repeat or the radius is negative or not finite.
  FleetSeparation(std::vector<std::uint32_t> vehicle_ids, double near_miss_radius_m);

  /// Vehicle `vehicle` (index into vehicle_ids) at `step`. A position that is not finite
  /// ends its track there (a diverged vehicle): its later steps are not compared.
  void add(std::size_t vehicle, std::uint64_t step, double time_s, const Eigen::Vector3d& position_ned_m);
  /// Over every step received; the steps some vehicle has not sent are compared among
  /// the vehicles that sent them.
  FleetMetrics metrics() const;

 private:
  struct Sample {
    double time_s = 0.0;
    Eigen::Vector3d position_ned_m;
    bool present = false;
  };
  struct Pending {
    std::vector<Sample> samples;
    std::size_t count = 0;
  };
  struct Pair {
    PairApproach approach;
    std::uint64_t step = 0;  ///< of approach.distance_m
    bool compared = false;
  };
  static void compare(std::vector<Pair>& pairs, std::size_t n, std::uint64_t step, const std::vector<Sample>& s,
                      double radius_m);
  bool complete(std::uint64_t step, const Pending& p) const;
  void settle(std::map<std::uint64_t, Pending>::iterator it);

  std::vector<std::uint32_t> ids_;
  double radius_m_;
  std::vector<std::optional<std::uint64_t>> ends_at_;  ///< first step not finite, per vehicle
  std::vector<Pair> pairs_;  ///< (i, j), i < j, row by row
  std::map<std::uint64_t, Pending> pending_;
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
