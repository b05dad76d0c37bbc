#include "control_step.hpp"

#include <spdlog/spdlog.h>

#include "wire_limits.hpp"
#include "tf/bridge/messages.hpp"
#include "tf/bridge/reference.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/service/step_messages.hpp"

namespace tf::controller {
namespace {

// Refusals are logged when their count reaches a power of two: every attack shows up in
// the log without a flood of lines filling it.
bool log_due(std::uint64_t count) { return (count & (count - 1)) == 0; }

sim::ControlMode failsafe_mode(control::FailsafePhase phase) {
  return phase == control::FailsafePhase::kLevel ? sim::ControlMode::kFailsafeLevel
                                                 : sim::ControlMode::kFailsafeDescent;
}

// Deeper than the table's 4: every setpoint of a burst is checked and counted (memory
// stays bounded: 64 samples of 300 bytes).
// Lockstep: every status, and the first ones to late joiners. Real time: the newest
// (the table's keep-last depth, also served to late joiners) and never a wait: a keep-all
// writer blocked the control loop while a reliable reader of the status (a launcher's
// monitor on another host) was unreachable, until its acknowledgements came back, and the
// vehicle crashed (fleet_faults_test).
dds::QosOverrides status_qos(const service::Node& node) {
  dds::QosOverrides q = service::lockstep_qos();
  if (node.realtime()) {
    q.history_depth.reset();
    q.late_joiner_depth = dds::topic_spec("controller_status").history_depth;
    q.max_blocking = std::chrono::milliseconds(1);
  }
  return q;
}

dds::QosOverrides reference_qos() {
  dds::QosOverrides q;
  q.history_depth = 64;
  return q;
}

}  // namespace

ControlStep::ControlStep(service::Node& node, sim::ControllerRole& control, const LearnerSession* learner)
    : node_(node),
      control_(control),
      learner_(learner),
      command_writer_(node.participant(), dds::topic_spec("actuator_command"), node.step_writer_qos(node.stream_qos())),
      status_writer_(node.participant(), dds::topic_spec("controller_status"), node.step_writer_qos(status_qos(node))),
      reference_reader_(node.participant(), dds::topic_spec("reference_setpoint"), reference_qos()),
      external_(node.spec().reference_envelope, node.spec().vehicle_id, node.spec().control_period_s),
      state_checks_(node.spec().vehicle_id, node.spec().control_period_s, node.spec().step_count(),
                    node.spec().vehicle.rotor, !node.realtime()),
      state_deadline_(node.stream_qos().deadline.value_or(std::chrono::nanoseconds(0))) {}

void ControlStep::take_reference() {
  reference_reader_.take_each([&](const trustfly_ReferenceSetpoint& r, const dds_sample_info_t&) {
    const bool was_active = external_.active();
    const std::uint64_t step = last_state_ ? last_state_->step : 0;
    const double time_s = last_state_ ? last_state_->sim_time_s : 0.0;
    const control::SetpointVerdict verdict = external_.offer(bridge::received_setpoint(r), step, time_s, control_.reference());
    const auto& counts = external_.counters();
    if (!verdict.accepted() && log_due(counts.rejected)) {
      spdlog::warn("step {}: setpoint refused: {} ({} refused, {} accepted so far)", step, counts.last_reason.data(),
                   counts.rejected, counts.accepted);
    }
    if (!was_active && external_.active()) {
      spdlog::info(verdict.accepted() ? "external reference received: it takes over from the scenario trajectory"
                                      : "external reference refused before any valid one: holding position");
    }
  });
}

bool ControlStep::accept(const trustfly_VehicleState& m) {
  const auto reason = state_checks_.accept(m);
  if (reason == bridge::InputReject::kNone) return true;
  ++states_rejected_;
  if (log_due(states_rejected_))
    spdlog::warn("step {}: measured state refused ({}; {} so far)", m.step, bridge::to_string(reason), states_rejected_);
  return false;
}

void ControlStep::answer(const trustfly_VehicleState& m, Clock::time_point received) {
  last_state_ = m;
  publish(m, received);
}

void ControlStep::deadline_missed(std::uint32_t count) {
  deadline_misses_ += count;
  if (!failsafe_.active()) {
    spdlog::warn("measured state missed its deadline ({} ms): failsafe (level, hover thrust, then descent)",
                 std::chrono::duration<double, std::milli>(state_deadline_).count());
    node_.running("failsafe: measured state missed its deadline");
  }
  failsafe_.trigger(now_s(), bridge::rigid_body_state(*last_state_));
}

void ControlStep::state_on_time() {
  const bool was_active = failsafe_.active();
  failsafe_.input_on_time(now_s());
  if (was_active && !failsafe_.active()) {
    spdlog::info("measured state back on time: failsafe ended");
    node_.running("realtime");
  }
}

void ControlStep::report_reference_failsafe(std::uint64_t step) {
  if (external_.failsafe_active() == reference_failsafe_) return;
  reference_failsafe_ = external_.failsafe_active();
  if (reference_failsafe_) {
    spdlog::warn("step {}: only refused setpoints for {} s: failsafe (level, hover thrust, then descent)", step,
                 node_.spec().reference_envelope.reject_failsafe_s);
    node_.running("failsafe: external setpoints refused");
  } else {
    spdlog::info("step {}: valid setpoints again: failsafe ended", step);
    node_.running();
  }
}

// `m` is a state whose fields are all finite; `received` is empty for a failsafe repeat,
// which has no state of its own (simulation time does not advance: dt = 0, no adaptation).
void ControlStep::publish(const trustfly_VehicleState& m, std::optional<Clock::time_point> received) {
  const double t_wall = now_s();
  const double sim_time_s = m.sim_time_s;
  const dynamics::RigidBodyState measured = bridge::rigid_body_state(m);
  const trajectory::ReferencePoint* ref = external_.reference(sim_time_s, measured);
  report_reference_failsafe(m.step);
  trajectory::ReferencePoint failsafe_ref;
  if (failsafe_.active()) {
    failsafe_ref = failsafe_.reference(t_wall);
    ref = &failsafe_ref;
  }
  const Eigen::Vector3d measured_acceleration_ned_mps2(m.acceleration_ned_mps2[0], m.acceleration_ned_mps2[1],
                                                      m.acceleration_ned_mps2[2]);
  bridge::ActuatorCommand command = control_.compute(sim_time_s, measured, ref, &measured_acceleration_ned_mps2);
  if (failsafe_.active()) {
    command.mode = failsafe_mode(failsafe_.phase(t_wall));
  } else if (external_.failsafe_active()) {
    command.mode = failsafe_mode(external_.failsafe_phase(sim_time_s));
  }
  const bridge::Stamp stamp{m.vehicle_id, m.step, sim_time_s, core::wall_time_ns()};
  node_.write(command_writer_, bridge::to_message(stamp, command));
  if (received) loop_latency_.add(std::chrono::duration<double>(Clock::now() - *received).count());
  auto status = service::controller_status_message(stamp, control_, command, external_.active());
  service::fill_setpoint_status(status, external_.counters(), external_.failsafe_active());
  status.commands_replaced = static_cast<std::uint32_t>(control_.commands_replaced());
  status.states_rejected = states_rejected_;
  status.deadline_misses = deadline_misses_;
  const sim::LatencySummary latency = loop_latency_.summary();  // stops at the p99 bin: cheap
  status.loop_latency_p50_s = latency.p50_s;
  status.loop_latency_p99_s = latency.p99_s;
  status.loop_latency_max_s = latency.max_s;
  add_refusals(status, learner_ ? &learner_->snapshots() : nullptr, learner_ ? &learner_->adoption() : nullptr,
               learner_ ? learner_->reports() : nullptr);
  node_.write(status_writer_, status);
}

}  // namespace tf::controller
