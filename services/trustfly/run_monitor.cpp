#include "run_monitor.hpp"

#include <dds/dds.h>

#include <algorithm>

#include <spdlog/spdlog.h>

#include "tf/bridge/messages.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/sim/roles.hpp"

namespace tf::cli {
namespace {

// Real time: keep every state (the metrics need all of them) and request no deadline, so
// the reader matches the plant's volatile writer whatever deadline it offers (5 periods).
// Lockstep readers take the streams' own QoS (service::lockstep_qos).
dds::QosOverrides keep_all() {
  dds::QosOverrides o;
  o.deadline = std::chrono::nanoseconds(0);
  o.history_depth = 0;
  return o;
}

dds::QosOverrides newest_few() {
  dds::QosOverrides o;
  o.deadline = std::chrono::nanoseconds(0);
  o.history_depth = 4;
  return o;
}

}  // namespace

const char* to_string(trustfly_ServiceState state) {
  switch (state) {
    case trustfly_SERVICE_STATE_STARTING: return "STARTING";
    case trustfly_SERVICE_STATE_READY: return "READY";
    case trustfly_SERVICE_STATE_RUNNING: return "RUNNING";
    case trustfly_SERVICE_STATE_STOPPING: return "STOPPING";
    case trustfly_SERVICE_STATE_FINISHED: return "FINISHED";
    case trustfly_SERVICE_STATE_FAILED: return "FAILED";
  }
  return "?";
}

RunMonitor::RunMonitor(const dds::Participant& participant, const sim::ScenarioSpec& spec, std::uint64_t run_seed,
                       bool lockstep)
    : spec_(spec),
      run_seed_(run_seed),
      truth_(participant, dds::topic_spec("state_true"), lockstep ? service::lockstep_qos() : keep_all()),
      status_(participant, dds::topic_spec("controller_status"), newest_few()),
      heartbeat_filter_(heartbeat_cap_.filter()),
      heartbeats_(participant, dds::topic_spec("heartbeat"), {}, &heartbeat_filter_) {}

void RunMonitor::poll() {
  heartbeats_.take_each([&](const trustfly_ServiceHeartbeat& b, const dds_sample_info_t&) {
    HeartbeatSeen& seen = beats_[static_cast<pid_t>(b.pid)];
    seen.service_name = b.service_name;
    seen.state = b.state;
    seen.detail = b.detail;
    seen.step = b.step;
    seen.sim_time_s = b.sim_time_s;
    seen.uptime_s = b.uptime_s;
    seen.received_at = std::chrono::steady_clock::now();
  });
  status_.take_each([&](const trustfly_ControllerStatus& s, const dds_sample_info_t&) {
    if (s.vehicle_id != spec_.vehicle_id) return;
    if (controller_id_.empty()) controller_id_ = s.controller_id;
    external_reference_active_ = external_reference_active_ || s.external_reference_active;
    deadline_misses_ = std::max(deadline_misses_, s.deadline_misses);
    controller_loop_latency_ = {s.loop_latency_p50_s, s.loop_latency_p99_s, s.loop_latency_max_s};
    setpoints_.accepted = std::max(setpoints_.accepted, s.setpoints_accepted);
    if (s.setpoints_rejected > setpoints_.rejected) {
      setpoints_.rejected = s.setpoints_rejected;
      setpoints_.last_reason = s.last_setpoint_reject_reason;
    }
    setpoints_.failsafe = setpoints_.failsafe || s.reference_failsafe_active;
  });
  truth_.take_each(
      [&](const trustfly_VehicleState& m, const dds_sample_info_t&) {
        if (m.vehicle_id != spec_.vehicle_id) return;
        const auto now = std::chrono::steady_clock::now();
        if (tracking_.samples() > 0 && m.step <= tracking_.last_step()) {
          // The plant started the scenario over (a restart): measure its latest run.
          ++plant_restarts_;
          tracking_.reset();
          first_received_.reset();
          missing_states_ = 0;
          first_state_.reset();
        }
        const std::uint64_t expected = tracking_.samples() == 0 ? 0 : tracking_.last_step() + 1;
        if (m.step != expected) missing_states_ += m.step - expected;
        if (!first_state_) first_state_ = now;
        last_state_ = now;
        // Exactly what the embedded runner records for the metrics: the true state and the
        // scenario's reference sampled at the state's time (the controller samples the
        // same trajectory at the same double).
        const dynamics::RigidBodyState truth = bridge::rigid_body_state(m);
        const sim::StepRecord row =
            sim::make_step_record(m.step, m.sim_time_s, truth, truth, spec_.trajectory->sample(m.sim_time_s));
        if (!first_received_) first_received_ = row;
        tracking_.add(row);
      },
      1u << 20);
}

const HeartbeatSeen* RunMonitor::heartbeat(pid_t pid) const {
  const auto it = beats_.find(pid);
  return it == beats_.end() ? nullptr : &it->second;
}

namespace {
bool same_bits(const dynamics::RigidBodyState& a, const dynamics::RigidBodyState& b) {
  // Exact comparison on purpose: the check is that the two runs are the same run.
  return a.position_ned_m == b.position_ned_m && a.velocity_ned_mps == b.velocity_ned_mps &&
         a.R_ned_from_body == b.R_ned_from_body && a.angular_velocity_body_radps == b.angular_velocity_body_radps;
}
}  // namespace

std::uint64_t RunMonitor::complete_prefix(const std::string& controller, bool lockstep) {
  if (!first_received_ || first_received_->step == 0) return 0;
  const std::uint64_t first = first_received_->step;
  if (!lockstep && first != 1) return 0;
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
      spdlog::warn("states 0..{} were published before the launcher's reader matched, and flying them here does "
                   "not reproduce state {} exactly: the metrics cover steps {}..{} only",
                   first - 1, first, first, tracking_.last_step());
      return 0;
    }
  }
  if (first == 1) {
    spdlog::info("state 0 was published before the launcher's reader matched; it is the scenario's initial state");
  } else {
    spdlog::info("states 0..{} were published before the launcher's reader matched; flown again here from the "
                 "scenario (checked: state {} is reproduced bit for bit)",
                 first - 1, first);
  }
  for (const auto& row : prefix) tracking_.add(row);
  missing_states_ -= first;
  reconstructed_states_ = first;
  return first;
}

double RunMonitor::wall_s() const {
  if (!first_state_ || !last_state_) return 0.0;
  return std::chrono::duration<double>(*last_state_ - *first_state_).count();
}

ForeignWriterWatch::ForeignWriterWatch(const dds::Participant& participant, std::vector<std::string> topics)
    : topics_(std::move(topics)), found_(topics_.size(), false) {
  if (topics_.empty()) return;
  reader_ = dds::Entity(dds::check(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
                                   "creating a reader of DCPSPublication (writer discovery)"));
}

void ForeignWriterWatch::poll() {
  if (!reader_) return;
  constexpr std::size_t kBatch = 32;
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  while (true) {
    const dds_return_t n = dds_take(reader_.handle(), samples, infos, kBatch, kBatch);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data || infos[i].instance_state != DDS_IST_ALIVE) continue;
      const auto* endpoint = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      for (std::size_t t = 0; t < topics_.size(); ++t) {
        if (!found_[t] && endpoint->topic_name && topics_[t] == endpoint->topic_name) {
          found_[t] = true;
          spdlog::info("foreign role '{}': writer discovered (type {})", topics_[t],
                       endpoint->type_name ? endpoint->type_name : "?");
        }
      }
    }
    dds_return_loan(reader_.handle(), samples, n);
    if (static_cast<std::size_t>(n) < kBatch) break;
  }
}

bool ForeignWriterWatch::discovered(const std::string& topic) const {
  for (std::size_t t = 0; t < topics_.size(); ++t)
    if (topics_[t] == topic) return found_[t];
  return false;
}

const std::string* ForeignWriterWatch::first_missing() const {
  for (std::size_t t = 0; t < topics_.size(); ++t)
    if (!found_[t]) return &topics_[t];
  return nullptr;
}

}  // namespace tf::cli
