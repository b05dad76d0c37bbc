#include "run_monitor.hpp"

#include <dds/dds.h>

#include <algorithm>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "tf/bridge/messages.hpp"
#include "tf/service/service_runtime.hpp"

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

launch::ControllerReport report_of(const trustfly_ControllerStatus& s) {
  launch::ControllerReport r;
  r.controller_id = s.controller_id;
  r.external_reference_active = s.external_reference_active;
  r.deadline_misses = s.deadline_misses;
  r.loop_latency_p50_s = s.loop_latency_p50_s;
  r.loop_latency_p99_s = s.loop_latency_p99_s;
  r.loop_latency_max_s = s.loop_latency_max_s;
  r.setpoints_accepted = s.setpoints_accepted;
  r.setpoints_rejected = s.setpoints_rejected;
  r.last_setpoint_reject_reason = s.last_setpoint_reject_reason;
  r.reference_failsafe_active = s.reference_failsafe_active;
  r.snapshots_applied = s.snapshots_applied;
  r.snapshots_rejected = s.snapshots_rejected;
  r.last_snapshot_reject_reason = s.last_reject_reason;
  r.snapshots_foreign = s.snapshots_foreign;
  r.reports_foreign = s.reports_foreign;
  r.learner_claims_foreign = s.learner_claims_foreign;
  r.wire_samples_refused = s.wire_samples_refused;
  r.last_wire_refusal = s.last_wire_refusal;
  r.commands_replaced = s.commands_replaced;
  r.states_rejected = s.states_rejected;
  return r;
}

std::vector<std::uint32_t> ids_of(const std::vector<MonitoredVehicle>& vehicles) {
  std::vector<std::uint32_t> ids;
  for (const auto& v : vehicles) ids.push_back(v.vehicle_id);
  return ids;
}

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

launch::BeatState beat_state(trustfly_ServiceState s) {
  switch (s) {
    case trustfly_SERVICE_STATE_STARTING: return launch::BeatState::kStarting;
    case trustfly_SERVICE_STATE_READY: return launch::BeatState::kReady;
    case trustfly_SERVICE_STATE_RUNNING: return launch::BeatState::kRunning;
    case trustfly_SERVICE_STATE_STOPPING: return launch::BeatState::kStopping;
    case trustfly_SERVICE_STATE_FINISHED: return launch::BeatState::kFinished;
    case trustfly_SERVICE_STATE_FAILED: return launch::BeatState::kFailed;
  }
  return launch::BeatState::kStarting;
}

const char* to_string(trustfly_ServiceState state) { return launch::to_string(beat_state(state)); }

RunMonitor::RunMonitor(const dds::Participant& participant, const std::vector<MonitoredVehicle>& vehicles,
                       bool lockstep, double near_miss_radius_m)
    : truth_(participant, dds::topic_spec("state_true"), lockstep ? service::lockstep_qos() : keep_all()),
      status_(participant, dds::topic_spec("controller_status"), newest_few()),
      heartbeat_filter_(heartbeat_cap_.filter()),
      heartbeats_(participant, dds::topic_spec("heartbeat"), {}, &heartbeat_filter_),
      vehicle_ids_(ids_of(vehicles)),
      separation_(vehicle_ids_, near_miss_radius_m) {
  for (const auto& v : vehicles) trackers_.push_back(std::make_unique<launch::VehicleTracker>(*v.spec, v.seed));
}

std::optional<std::size_t> RunMonitor::index_of(std::uint32_t vehicle_id) const {
  const auto it = std::find(vehicle_ids_.begin(), vehicle_ids_.end(), vehicle_id);
  if (it == vehicle_ids_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - vehicle_ids_.begin());
}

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
    if (const auto v = index_of(b.vehicle_id)) trackers_[*v]->add_heartbeat_detail(b.pid, seen.detail);
  });
  status_.take_each([&](const trustfly_ControllerStatus& s, const dds_sample_info_t&) {
    if (const auto v = index_of(s.vehicle_id)) trackers_[*v]->add_status(report_of(s));
  });
  truth_.take_each(
      [&](const trustfly_VehicleState& m, const dds_sample_info_t&) {
        const auto v = index_of(m.vehicle_id);
        if (!v) return;  // not a vehicle of this set
        const sim::StepRecord& row =
            trackers_[*v]->add_state(m.step, m.sim_time_s, bridge::rigid_body_state(m), seconds_now());
        separation_.add(*v, row.step, row.time_s, row.truth.position_ned_m);
      },
      1u << 20);
}

const HeartbeatSeen* RunMonitor::heartbeat(pid_t pid) const {
  const auto it = beats_.find(pid);
  return it == beats_.end() ? nullptr : &it->second;
}

void RunMonitor::complete_prefixes(const std::vector<std::string>& controllers, bool lockstep) {
  if (controllers.size() != trackers_.size())
    throw std::logic_error("complete_prefixes: one controller per vehicle");
  for (std::size_t v = 0; v < trackers_.size(); ++v)
    for (const auto& row : trackers_[v]->complete_prefix(controllers[v], lockstep))
      separation_.add(v, row.step, row.time_s, row.truth.position_ned_m);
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
