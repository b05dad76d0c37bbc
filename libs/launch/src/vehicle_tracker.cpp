#include "tf/launch/vehicle_tracker.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "tf/sim/embedded_run.hpp"
#include "tf/sim/roles.hpp"

namespace tf::launch {
namespace {

bool same_bits(const dynamics::RigidBodyState& a, const dynamics::RigidBodyState& b) {
  // Exact comparison on purpose: the check is that the two runs are the same run.
  return a.position_ned_m == b.position_ned_m && a.velocity_ned_mps == b.velocity_ned_mps &&
         a.R_ned_from_body == b.R_ned_from_body && a.angular_velocity_body_radps == b.angular_velocity_body_radps;
}

// What the controller's heartbeat says while it flies the base law alone
// (services/controller: "fallback to the base law: <why>").
constexpr std::string_view kFallbackDetail = "fallback to the base law";

}  // namespace

VehicleTracker::VehicleTracker(const sim::ScenarioSpec& spec, std::uint64_t run_seed)
    : spec_(spec), run_seed_(run_seed) {}

const sim::StepRecord& VehicleTracker::add_state(std::uint64_t step, double time_s,
                                                 const dynamics::RigidBodyState& truth, double wall_s) {
  if (tracking_.samples() > 0 && step <= tracking_.last_step()) {
    // The plant started the scenario over (a restart): measure its latest run.
    ++plant_restarts_;
    tracking_.reset();
    first_received_.reset();
    missing_states_ = 0;
    first_wall_s_.reset();
  }
  const std::uint64_t expected = tracking_.samples() == 0 ? 0 : tracking_.last_step() + 1;
  if (step != expected) missing_states_ += step - expected;
  if (!first_wall_s_) first_wall_s_ = wall_s;
  last_wall_s_ = wall_s;
  // Exactly what the embedded runner records for the metrics: the true state and the
  // scenario's reference sampled at the state's time (the controller samples the same
  // trajectory at the same double).
  newest_record_ = sim::make_step_record(step, time_s, truth, truth, spec_.trajectory->sample(time_s));
  if (!first_received_) first_received_ = newest_record_;
  tracking_.add(newest_record_);
  return newest_record_;
}

void VehicleTracker::add_status(const ControllerReport& s) {
  if (controller_id_.empty()) controller_id_ = s.controller_id;
  external_reference_active_ = external_reference_active_ || s.external_reference_active;
  failsafe_ = failsafe_ || s.reference_failsafe_active;
  // Counters only grow; a status that arrives late must not lower them.
  const ControllerReport previous = newest_;
  newest_ = s;
  newest_.setpoints_accepted = std::max(previous.setpoints_accepted, s.setpoints_accepted);
  if (s.setpoints_rejected <= previous.setpoints_rejected) {
    newest_.setpoints_rejected = previous.setpoints_rejected;
    newest_.last_setpoint_reject_reason = previous.last_setpoint_reject_reason;
  }
  VehicleFaults& f = faults_;
  f.deadline_misses = std::max(f.deadline_misses, s.deadline_misses);
  f.snapshots_applied = std::max(f.snapshots_applied, s.snapshots_applied);
  if (s.snapshots_rejected > f.snapshots_rejected) {
    f.snapshots_rejected = s.snapshots_rejected;
    f.last_snapshot_reject_reason = s.last_snapshot_reject_reason;
  }
  f.snapshots_foreign = std::max(f.snapshots_foreign, s.snapshots_foreign);
  f.reports_foreign = std::max(f.reports_foreign, s.reports_foreign);
  f.learner_claims_foreign = std::max(f.learner_claims_foreign, s.learner_claims_foreign);
  if (s.wire_samples_refused > f.wire_samples_refused) {
    f.wire_samples_refused = s.wire_samples_refused;
    f.last_wire_refusal = s.last_wire_refusal;
  }
  f.commands_replaced = std::max(f.commands_replaced, s.commands_replaced);
  f.states_rejected = std::max(f.states_rejected, s.states_rejected);
}

void VehicleTracker::add_heartbeat_detail(int pid, const std::string& detail) {
  const bool fallback = detail.starts_with(kFallbackDetail);
  if (fallback && fallback_pid_ != pid) {
    ++faults_.fallbacks_seen;
    fallback_pid_ = pid;
  } else if (!fallback && fallback_pid_ == pid) {
    fallback_pid_ = 0;
  }
}

std::vector<sim::StepRecord> VehicleTracker::complete_prefix(const std::string& controller, bool lockstep) {
  if (!first_received_ || first_received_->step == 0) return {};
  const std::uint64_t first = first_received_->step;
  if (!lockstep && first != 1) return {};
  // Added only once the check below passed (the sums are exact: order does not matter).
  std::vector<sim::StepRecord> prefix;
  sim::PlantRole plant(spec_, run_seed_);
  sim::DisturbanceRole disturbance(spec_, run_seed_);
  std::optional<sim::ControllerRole> control;
  if (first > 1) control.emplace(spec_, controller);
  for (std::uint64_t k = 0; k < first; ++k) {
    const double t = plant.time_s();
    prefix.push_back(sim::make_step_record(k, t, plant.truth(), plant.truth(), spec_.trajectory->sample(t)));
    if (k + 1 == first) break;
    // The order of the embedded runner: disturbance and command from state k, then advance.
    const auto& wrench = disturbance.compute(t, plant.truth());
    const auto& command = control->compute(t, plant.measured());
    plant.advance(command.rotor_speed_cmd_radps, wrench.total);
  }
  if (first > 1) {
    // Advance to step `first` and check it against the state the plant published.
    const double t = plant.time_s();
    const auto& wrench = disturbance.compute(t, plant.truth());
    const auto& command = control->compute(t, plant.measured());
    plant.advance(command.rotor_speed_cmd_radps, wrench.total);
    if (plant.time_s() != first_received_->time_s || !same_bits(plant.truth(), first_received_->truth)) {
      spdlog::warn("vehicle {}: states 0..{} were published before the launcher's reader matched, and flying them "
                   "here does not reproduce state {} exactly: the metrics cover steps {}..{} only",
                   spec_.vehicle_id, first - 1, first, first, tracking_.last_step());
      return {};
    }
  }
  if (first == 1) {
    spdlog::info("vehicle {}: state 0 was published before the launcher's reader matched; it is the scenario's "
                 "initial state",
                 spec_.vehicle_id);
  } else {
    spdlog::info("vehicle {}: states 0..{} were published before the launcher's reader matched; flown again here "
                 "from the scenario (checked: state {} is reproduced bit for bit)",
                 spec_.vehicle_id, first - 1, first);
  }
  for (const auto& row : prefix) tracking_.add(row);
  missing_states_ -= first;
  reconstructed_states_ = first;
  return prefix;
}

}  // namespace tf::launch
