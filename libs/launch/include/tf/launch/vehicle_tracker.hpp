#pragma once
// One vehicle as `trustfly up` measures it from what its services publish: the true
// states (the run's tracking metrics, computed as `trustfly sim` computes them, in
// constant memory) and what its controller reported (its name, the faults it saw on the
// wire, the learner fallbacks). Pure: the run monitor (services/trustfly) reads DDS and
// hands the samples over as library values.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tf/sim/run_record.hpp"
#include "tf/sim/scenario.hpp"
#include "tf/sim/tracking_accumulator.hpp"

namespace tf::launch {

/// What one controller status said (trustfly/controller/status, docs/topics.md); the
/// counters are since the controller's start.
struct ControllerReport {
  std::string controller_id;
  bool external_reference_active = false;
  std::uint32_t deadline_misses = 0;
  double loop_latency_p50_s = 0.0, loop_latency_p99_s = 0.0, loop_latency_max_s = 0.0;
  std::uint32_t setpoints_accepted = 0, setpoints_rejected = 0;
  std::string last_setpoint_reject_reason;
  bool reference_failsafe_active = false;
  std::uint32_t snapshots_applied = 0, snapshots_rejected = 0;
  std::string last_snapshot_reject_reason;  ///< "stale" is a late snapshot
  std::uint32_t snapshots_foreign = 0, reports_foreign = 0, learner_claims_foreign = 0;
  std::uint32_t wire_samples_refused = 0;
  std::string last_wire_refusal;
  std::uint32_t commands_replaced = 0, states_rejected = 0;
};

/// The faults a vehicle's controller reported over the run (the largest count seen: the
/// counters only grow), and the fallbacks to the base law it announced.
struct VehicleFaults {
  std::uint32_t snapshots_applied = 0, snapshots_rejected = 0;
  std::string last_snapshot_reject_reason;
  std::uint32_t snapshots_foreign = 0, reports_foreign = 0, learner_claims_foreign = 0;
  std::uint32_t wire_samples_refused = 0;
  std::string last_wire_refusal;
  std::uint32_t commands_replaced = 0, states_rejected = 0, deadline_misses = 0;
  /// Times its heartbeat turned to "fallback to the base law" (a fallback shorter than the
  /// launcher's look at the heartbeats, ~10 ms, can go unseen).
  std::uint32_t fallbacks_seen = 0;
};

class VehicleTracker {
 public:
  /// `spec`: the vehicle's scenario (the reference of its metrics); `run_seed`: its
  /// plant's and disturbance's seed (complete_prefix flies with it). Keeps a reference.
  VehicleTracker(const sim::ScenarioSpec& spec, std::uint64_t run_seed);

  /// A true state at `wall_s` (the launcher's monotonic clock). A step at or before the
  /// newest one means the plant started the scenario over: the metrics restart with it.
  /// Returns the record added.
  const sim::StepRecord& add_state(std::uint64_t step, double time_s, const dynamics::RigidBodyState& truth,
                                   double wall_s);
  void add_status(const ControllerReport& report);
  /// A heartbeat detail of one of the vehicle's services; counts the fallbacks.
  void add_heartbeat_detail(int pid, const std::string& detail);

  /// Fills in the states the plant published before the launcher's reader matched,
  /// steps 0..s-1, after the run:
  ///  - lockstep: by flying steps 0..s-1 with the same roles here (the run is
  ///    deterministic; that is what makes it bit-identical to `trustfly sim`), accepted
  ///    only if the state it reaches at step s equals the received state s bit for bit;
  ///  - real time: only state 0 (s == 1), which is the scenario's initial state.
  /// Returns the records filled in (none if none was missing or the check failed).
  std::vector<sim::StepRecord> complete_prefix(const std::string& controller, bool lockstep);

  sim::TrackingMetrics metrics() const { return tracking_.metrics(); }
  /// States received (and reconstructed) of the current run, and their step range.
  std::uint64_t states() const { return tracking_.samples(); }
  std::uint64_t first_step() const { return tracking_.first_step(); }
  std::uint64_t last_step() const { return tracking_.last_step(); }
  /// States that did not arrive in sequence (a gap, or the run started before the reader).
  std::uint64_t missing_states() const { return missing_states_; }
  std::uint64_t reconstructed_states() const { return reconstructed_states_; }
  unsigned plant_restarts() const { return plant_restarts_; }
  /// Wall time from the first state to the last, s.
  double wall_s() const { return first_wall_s_ ? last_wall_s_ - *first_wall_s_ : 0.0; }

  const std::string& controller_id() const { return controller_id_; }
  bool external_reference_active() const { return external_reference_active_; }
  /// The newest status's loop latency and setpoint counters.
  const ControllerReport& newest_status() const { return newest_; }
  bool reference_failsafe_flown() const { return failsafe_; }
  const VehicleFaults& faults() const { return faults_; }
  const sim::ScenarioSpec& spec() const { return spec_; }

 private:
  const sim::ScenarioSpec& spec_;
  std::uint64_t run_seed_;
  sim::TrackingAccumulator tracking_;
  std::optional<sim::StepRecord> first_received_;  ///< of the current run (complete_prefix checks it)
  sim::StepRecord newest_record_;
  std::uint64_t reconstructed_states_ = 0, missing_states_ = 0;
  unsigned plant_restarts_ = 0;
  std::optional<double> first_wall_s_;
  double last_wall_s_ = 0.0;
  std::string controller_id_;
  bool external_reference_active_ = false, failsafe_ = false;
  ControllerReport newest_;
  VehicleFaults faults_;
  int fallback_pid_ = 0;  ///< the process whose newest detail was a fallback (0: none)
};

}  // namespace tf::launch
