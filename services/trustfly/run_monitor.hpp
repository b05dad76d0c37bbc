#pragma once
// What `trustfly up` watches on DDS during a run: the services' heartbeats (readiness,
// the plant's FINISHED), every true state (the run's tracking metrics, computed as
// `trustfly sim` computes them), the controller's status (its name, whether an external
// reference took over), and the discovery of writers left to foreign participants.
#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tf/dds/endpoint.hpp"
#include "tf/dds/heartbeat_cap.hpp"
#include "tf/sim/run_record.hpp"
#include "tf/sim/tracking_accumulator.hpp"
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

const char* to_string(trustfly_ServiceState state);

class RunMonitor {
 public:
  /// `run_seed`: the plant's and the disturbance's (for complete_prefix). `lockstep`: the
  /// run's mode, which the reader of the true state must match.
  ///
  /// Construct it before the plant starts: its reader of the true state then exists from
  /// the start. That is safe: the plant's peer wait needs the disturbance's and the
  /// controller's own participants among its readers, so a reader of ours cannot make it
  /// start early. In lockstep the reader asks for the streams' late-joiner history
  /// (transient-local), so a plant that outruns discovery (200 steps in 0.1 s) still hands
  /// over its newest states, and complete_prefix fills in the ones before them; a reader
  /// created only at the plant's RUNNING beat once left the launcher no state at all.
  RunMonitor(const dds::Participant& participant, const sim::ScenarioSpec& spec, std::uint64_t run_seed,
             bool lockstep);

  /// Takes everything that arrived.
  void poll();

  /// The newest heartbeat of the process `pid`, if one was seen.
  const HeartbeatSeen* heartbeat(pid_t pid) const;
  /// Heartbeats refused because dds::HeartbeatCap's services were already tracked.
  std::uint64_t heartbeats_refused() const { return heartbeat_cap_.refused(); }

  /// The tracking metrics of the plant's current run (steps 0..k) as the embedded runner
  /// computes them: the true state against the scenario's reference at its sim time,
  /// kept as running sums (constant memory, whatever the run's length).
  sim::TrackingMetrics metrics() const { return tracking_.metrics(); }
  /// States received (and reconstructed) of the current run, and their step range.
  std::uint64_t states() const { return tracking_.samples(); }
  std::uint64_t first_step() const { return tracking_.first_step(); }
  std::uint64_t last_step() const { return tracking_.last_step(); }
  /// States that did not arrive in sequence (a gap, or the run started before the reader).
  std::uint64_t missing_states() const { return missing_states_; }
  /// Times the plant restarted the scenario (its state went back to step 0).
  unsigned plant_restarts() const { return plant_restarts_; }
  /// Fills in the states the plant published before the state reader matched (see
  /// observe_states), steps 0..s-1, after the run:
  ///  - lockstep: by flying steps 0..s-1 with the same roles in this process (the run is
  ///    deterministic; that is what makes it bit-identical to `trustfly sim`), accepted
  ///    only if the state it reaches at step s equals the received state s bit for bit;
  ///  - real time: only state 0 (s == 1), which is the scenario's initial state.
  /// Returns the number of states filled in (0 if none was missing or the check failed).
  std::uint64_t complete_prefix(const std::string& controller, bool lockstep);
  std::uint64_t reconstructed_states() const { return reconstructed_states_; }
  /// Wall time from the first state to the last, s.
  double wall_s() const;

  /// The controller's name from its status (empty if no status was seen).
  const std::string& controller_id() const { return controller_id_; }
  /// The controller's count of measured states that missed their deadline (real time).
  std::uint32_t deadline_misses() const { return deadline_misses_; }
  /// The controller's own state -> command latency (running p50/p99/max, s) from its
  /// newest status; all zero until one arrives.
  struct LoopLatency {
    double p50_s = 0.0, p99_s = 0.0, max_s = 0.0;
  };
  const LoopLatency& controller_loop_latency() const { return controller_loop_latency_; }
  /// Whether any controller status said an external reference was active.
  bool external_reference_active() const { return external_reference_active_; }
  /// The controller's setpoint counters from its newest status.
  struct Setpoints {
    std::uint32_t accepted = 0, rejected = 0;
    std::string last_reason;
    bool failsafe = false;  ///< any status said the reference failsafe flew
  };
  const Setpoints& setpoints() const { return setpoints_; }

 private:
  const sim::ScenarioSpec& spec_;
  std::uint64_t run_seed_;
  dds::Reader<trustfly_VehicleState> truth_;
  dds::Reader<trustfly_ControllerStatus> status_;
  dds::HeartbeatCap heartbeat_cap_;  // read by the filter: declared before the reader
  dds_topic_filter heartbeat_filter_;
  dds::Reader<trustfly_ServiceHeartbeat> heartbeats_;
  std::map<pid_t, HeartbeatSeen> beats_;
  sim::TrackingAccumulator tracking_;
  /// The first state received of the current run (complete_prefix checks it).
  std::optional<sim::StepRecord> first_received_;
  std::uint64_t reconstructed_states_ = 0;
  std::uint64_t missing_states_ = 0;
  unsigned plant_restarts_ = 0;
  std::optional<std::chrono::steady_clock::time_point> first_state_, last_state_;
  std::string controller_id_;
  bool external_reference_active_ = false;
  std::uint32_t deadline_misses_ = 0;
  LoopLatency controller_loop_latency_;
  Setpoints setpoints_;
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
