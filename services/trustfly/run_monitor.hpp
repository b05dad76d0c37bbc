#pragma once
// What `trustfly up` watches on DDS during a run: the services' heartbeats (readiness,
// the plant's FINISHED, a controller's fallbacks), every vehicle's true states and its
// controller's status (handed to its tf::launch::VehicleTracker: the tracking metrics as
// `trustfly sim` computes them, the faults it reported), the fleet's separation
// (sim::FleetSeparation, the code `trustfly sim --fleet` uses), and the discovery of
// writers left to foreign participants.
#include <sys/types.h>

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tf/dds/endpoint.hpp"
#include "tf/dds/heartbeat_cap.hpp"
#include "tf/launch/supervision.hpp"
#include "tf/launch/vehicle_tracker.hpp"
#include "tf/sim/fleet_metrics.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::cli {

struct HeartbeatSeen {
  std::string service_name;
  trustfly_ServiceState state = trustfly_SERVICE_STATE_STARTING;
  std::string detail;
  std::uint64_t step = 0;
  double sim_time_s = 0.0;
  double uptime_s = 0.0;
  std::chrono::steady_clock::time_point received_at{};  ///< of the newest beat, launcher's clock
};

/// The heartbeat's state as the launcher's state machine knows it, and its name.
launch::BeatState beat_state(trustfly_ServiceState state);
const char* to_string(trustfly_ServiceState state);

/// A vehicle to measure: its id, its scenario (kept by reference) and its run seed.
struct MonitoredVehicle {
  std::uint32_t vehicle_id = 0;
  const sim::ScenarioSpec* spec = nullptr;
  std::uint64_t seed = 0;
};

class RunMonitor {
 public:
  /// `lockstep`: the run's mode, which the reader of the true state must match.
  /// `near_miss_radius_m`: of the fleet metrics (used with two vehicles or more).
  ///
  /// Construct it before the plants start: its reader of the true state then exists from
  /// the start. That is safe: a plant's peer wait needs the disturbance's and the
  /// controller's own participants among its readers, so a reader of ours cannot make it
  /// start early. In lockstep the reader asks for the streams' late-joiner history
  /// (transient-local), so a plant that outruns discovery (200 steps in 0.1 s) still hands
  /// over its newest states, and complete_prefixes fills in the ones before them.
  RunMonitor(const dds::Participant& participant, const std::vector<MonitoredVehicle>& vehicles, bool lockstep,
             double near_miss_radius_m);

  /// Takes everything that arrived.
  void poll();

  /// The newest heartbeat of the process `pid`, if one was seen.
  const HeartbeatSeen* heartbeat(pid_t pid) const;
  /// Heartbeats refused because dds::HeartbeatCap's services were already tracked.
  std::uint64_t heartbeats_refused() const { return heartbeat_cap_.refused(); }

  std::size_t vehicle_count() const { return trackers_.size(); }
  /// In the order given to the constructor.
  const launch::VehicleTracker& vehicle(std::size_t i) const { return *trackers_.at(i); }
  /// After the run: each vehicle's states published before the reader matched
  /// (VehicleTracker::complete_prefix), `controllers[i]` flying vehicle i.
  void complete_prefixes(const std::vector<std::string>& controllers, bool lockstep);
  /// The fleet's minimum separation and near-misses over every state received.
  sim::FleetMetrics fleet_metrics() const { return separation_.metrics(); }

 private:
  std::optional<std::size_t> index_of(std::uint32_t vehicle_id) const;

  dds::Reader<trustfly_VehicleState> truth_;
  dds::Reader<trustfly_ControllerStatus> status_;
  dds::HeartbeatCap heartbeat_cap_;  // read by the filter: declared before the reader
  dds_topic_filter heartbeat_filter_;
  dds::Reader<trustfly_ServiceHeartbeat> heartbeats_;
  std::map<pid_t, HeartbeatSeen> beats_;
  std::vector<std::uint32_t> vehicle_ids_;
  std::vector<std::unique_ptr<launch::VehicleTracker>> trackers_;
  sim::FleetSeparation separation_;
};

/// Watches DDS discovery (the built-in DCPSPublication topic) for writers of the given
/// topic names, whatever their QoS and participant.
class ForeignWriterWatch {
 public:
  ForeignWriterWatch(const dds::Participant& participant, std::vector<std::string> topics);
  void poll();
  bool discovered(const std::string& topic) const;
  /// The first topic without a discovered writer, or nullptr when all have one.
  const std::string* first_missing() const;

 private:
  std::vector<std::string> topics_;
  std::vector<bool> found_;
  dds::Entity reader_;
};

}  // namespace tf::cli
