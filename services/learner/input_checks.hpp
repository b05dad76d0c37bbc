#pragma once
// Every received state and command is checked before it is learned from
// (bridge::ReceivedInputs: vehicle, finite, plausible, step and time); refused ones are
// counted per reason, logged when the count reaches a power of two (every attack is
// visible, none floods the log) and reported in the heartbeat's detail.
#include <array>
#include <string>

#include <spdlog/spdlog.h>

#include "tf/bridge/received_inputs.hpp"
#include "tf/service/service_runtime.hpp"

namespace tf::learner {

class InputChecks {
 public:
  /// `heartbeat`: the served vehicle's; `mode_detail` heads its detail (the run mode, and
  /// for a shared learner the vehicles it serves).
  InputChecks(const sim::ScenarioSpec& spec, bool realtime, service::Heartbeat& heartbeat, std::string mode_detail)
      : heartbeat_(heartbeat),
        mode_detail_(std::move(mode_detail)),
        vehicle_id_(spec.vehicle_id),
        inputs_(spec.vehicle_id, spec.control_period_s, spec.step_count(), spec.vehicle.rotor, !realtime) {}

  /// `running`: the heartbeat says RUNNING (else READY).
  template <class Message>
  bool accept(const Message& m, const char* what, bool running) {
    const auto reason = inputs_.accept(m);
    if (reason == bridge::InputReject::kNone) return true;
    const std::uint64_t n = inputs_.refused();
    if ((n & (n - 1)) != 0) return false;
    inputs_.describe(refusals_);
    spdlog::warn("vehicle {}: {} of step {} refused ({}), not learned from; {}", vehicle_id_, what, m.step,
                 bridge::to_string(reason), refusals_.data());
    heartbeat_.set_state(running ? trustfly_SERVICE_STATE_RUNNING : trustfly_SERVICE_STATE_READY,
                         mode_detail_ + "; " + refusals_.data());
    return false;
  }
  /// "; <counts per reason>" once something was refused, else "".
  std::string tail() {
    if (inputs_.refused() == 0) return "";
    inputs_.describe(refusals_);
    return std::string("; ") + refusals_.data();
  }
  /// The counts per reason, or that nothing was refused.
  std::string summary() {
    const std::string t = tail();
    return t.empty() ? "no state or command refused" : t.substr(2);
  }

 private:
  service::Heartbeat& heartbeat_;
  std::string mode_detail_;
  std::uint32_t vehicle_id_;
  bridge::ReceivedInputs inputs_;
  std::array<char, 512> refusals_{};  // the heartbeat carries its first 127 characters
};

}  // namespace tf::learner
