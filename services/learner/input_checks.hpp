#pragma once
// Every received state and command is checked before it is learned from
// (bridge::ReceivedInputs: vehicle, finite, plausible, step and time); refused ones are
// counted per reason, logged when the count reaches a power of two (every attack is
// visible, none floods the log) and reported in the heartbeat's detail.
#include <array>
#include <string>

#include <spdlog/spdlog.h>

#include "tf/service/node.hpp"
#include "tf/bridge/received_inputs.hpp"

namespace tf::learner {

class InputChecks {
 public:
  explicit InputChecks(service::Node& node)
      : node_(node),
        inputs_(node.spec().vehicle_id, node.spec().control_period_s, node.spec().step_count(),
                node.spec().vehicle.rotor, !node.realtime()) {}

  /// `running`: the heartbeat says RUNNING (else READY).
  template <class Message>
  bool accept(const Message& m, const char* what, bool running) {
    const auto reason = inputs_.accept(m);
    if (reason == bridge::InputReject::kNone) return true;
    const std::uint64_t n = inputs_.refused();
    if ((n & (n - 1)) != 0) return false;
    inputs_.describe(refusals_);
    spdlog::warn("{} of step {} refused ({}), not learned from; {}", what, m.step, bridge::to_string(reason),
                 refusals_.data());
    const std::string detail = node_.common().mode + "; " + refusals_.data();
    if (running) {
      node_.running(detail);
    } else {
      node_.ready(detail);
    }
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
  service::Node& node_;
  bridge::ReceivedInputs inputs_;
  std::array<char, 512> refusals_{};  // the heartbeat carries its first 127 characters
};

}  // namespace tf::learner
