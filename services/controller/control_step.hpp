#pragma once
// One answer of the controller: the reference (the scenario's trajectory, an external
// setpoint through the reference envelope, or a failsafe), the law's command for a
// measured state, and the status that goes with it. Nothing from the wire is trusted:
// a setpoint is checked and counted (sim::ExternalReference), a forged state is refused
// and not answered (bridge::ReceivedInputs), and the law's command is bounded
// (sim::ControllerRole).
#include <chrono>
#include <cstdint>
#include <optional>

#include "learner_session.hpp"
#include "tf/control/failsafe.hpp"
#include "tf/service/node.hpp"
#include "tf/sim/external_reference.hpp"
#include "tf/sim/latency_histogram.hpp"
#include "tf/bridge/received_inputs.hpp"
#include "tf/sim/roles.hpp"

namespace tf::controller {

class ControlStep {
 public:
  using Clock = std::chrono::steady_clock;
  ControlStep(service::Node& node, sim::ControllerRole& control, const LearnerSession* learner);

  /// Takes the external setpoints that have arrived: each is checked and counted, and
  /// logged when its count reaches a power of two.
  void take_reference();
  /// Checked as a state is taken, before a synchronous controller waits for the
  /// learner's answer to its step: the plant's states are finite, plausible and in order
  /// (bridge::ReceivedInputs), so a refused one was forged; it is counted (and logged when
  /// the count reaches a power of two), never answered and never reaches the law, and
  /// the genuine state of the step is answered as usual.
  bool accept(const trustfly_VehicleState& m);
  /// Answers an accepted measured state, taken at `received`, with its command and status.
  void answer(const trustfly_VehicleState& m, Clock::time_point received);
  /// Real time: the measured state missed its deadline `count` times: failsafe from the
  /// last state (level, hover thrust, then descent).
  void deadline_missed(std::uint32_t count);
  /// Real time: a state arrived in time (ends a deadline failsafe).
  void state_on_time();
  /// Real time, no state: the failsafe's command again, from the last state.
  void repeat_failsafe() { publish(*last_state_, std::nullopt); }
  bool failsafe_active() const { return failsafe_.active(); }
  const std::optional<trustfly_VehicleState>& last_state() const { return last_state_; }
  std::uint32_t deadline_misses() const { return deadline_misses_; }
  sim::LatencySummary latency() const { return loop_latency_.summary(); }
  /// Real time: a state older than this is a missed deadline (the state topic's QoS
  /// deadline reports the same; whichever is seen first triggers the failsafe).
  std::chrono::nanoseconds state_deadline() const { return state_deadline_; }
  dds::Writer<trustfly_ActuatorCommand>& command_writer() { return command_writer_; }
  dds::Writer<trustfly_ControllerStatus>& status_writer() { return status_writer_; }

 private:
  void publish(const trustfly_VehicleState& m, std::optional<Clock::time_point> received);
  void report_reference_failsafe(std::uint64_t step);
  double now_s() const { return std::chrono::duration<double>(Clock::now() - run_start_).count(); }

  service::Node& node_;
  sim::ControllerRole& control_;
  const LearnerSession* learner_;
  dds::Writer<trustfly_ActuatorCommand> command_writer_;
  dds::Writer<trustfly_ControllerStatus> status_writer_;
  dds::Reader<trustfly_ReferenceSetpoint> reference_reader_;
  control::Failsafe failsafe_{control::FailsafeParams{}};
  sim::ExternalReference external_;
  // The controller's own loop latency, state taken -> its command written, in a fixed
  // histogram (no allocation per step); its running p50/p99/max go into every status.
  sim::LatencyHistogram loop_latency_;
  bridge::ReceivedInputs state_checks_;
  std::optional<trustfly_VehicleState> last_state_;
  std::uint32_t states_rejected_ = 0;
  std::uint32_t deadline_misses_ = 0;
  bool reference_failsafe_ = false;
  const std::chrono::nanoseconds state_deadline_;
  const Clock::time_point run_start_ = Clock::now();
};

}  // namespace tf::controller
