#pragma once
// Fleets (issue 18): one manifest, N vehicles. The manifest's `vehicles:` (a count or a
// list with per-vehicle overrides) and its services as the template of ONE vehicle's set;
// expand_fleet turns them into the set `trustfly up` starts: every per-vehicle service once
// per vehicle (named <service>-v<id>, on that vehicle's own scenario file), the fleet-wide
// services (the logger, the viewer: they serve every vehicle) once. Pure: no processes,
// no files (the scenario texts are returned for the launcher to write).
//
// A learner per vehicle by default (`learners: per_vehicle`): a learner process's failure
// or restart then touches one vehicle only. `learners: shared` starts each learner service
// once for the whole fleet (trustfly-learner --vehicles): one process, each vehicle with
// its own ESN state, fewer processes and participants, but its death is every vehicle's
// (each controller falls back to its base law). docs/fleets.md has the figures.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tf::deploy {

struct FleetVehicle {
  std::uint32_t vehicle_id = 1;
  std::optional<std::uint64_t> seed;        ///< default: the manifest's (or the scenario's)
  std::array<double, 3> offset_ned_m{};     ///< the whole flight moved (start and trajectory), m
  std::optional<std::string> controller;    ///< replaces the controller service's --controller
  /// Core placement per template service name (`cpu:` per service); others keep the template's.
  std::map<std::string, std::vector<int>> cpus;
  std::string where;  ///< "file:line:col" of the entry
};

/// `learners:` how a fleet's learner services are started.
enum class LearnerPlacement {
  kPerVehicle,  ///< `per_vehicle` (default): learner-v<id>, one process per vehicle
  kShared,      ///< `shared`: one process serving every vehicle (--vehicles)
};
/// The YAML words of LearnerPlacement, in enum order.
inline constexpr const char* kLearnerPlacementNames[] = {"per_vehicle", "shared"};

struct Fleet {
  std::vector<FleetVehicle> vehicles;
  LearnerPlacement learners = LearnerPlacement::kPerVehicle;
  /// Any two vehicles closer than this at some step are a near-miss in the summary, m.
  double near_miss_radius_m = 1.0;
};

/// Default spacing of a `vehicles: N` fleet: vehicle i (1-based) is moved (i - 1) times
/// this (5 m east: clear of each other on every shipped scenario's shape).
inline constexpr std::array<double, 3> kDefaultVehicleSpacing_ned_m{0.0, 5.0, 0.0};

}  // namespace tf::deploy
