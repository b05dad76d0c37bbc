#pragma once
// The plant's inputs as refused, and its crash, as they happen: a log line when a count
// reaches a power of two (every attack is visible, none floods the log) and the counts in
// the heartbeat's detail.
#include <string>

#include <spdlog/spdlog.h>

#include "tf/service/node.hpp"
#include "tf/bridge/plant_inputs.hpp"
#include "tf/sim/roles.hpp"
#include "tf/sim/summary.hpp"

namespace tf::plant {

class InputWatch {
 public:
  explicit InputWatch(service::Node& node) : inputs_(node.spec().vehicle.rotor), node_(node) {}

  bool accept(const trustfly_ActuatorCommand& m) {
    return seen(inputs_.accept(m), inputs_.commands_refused(), m.step, "command");
  }
  bool accept(const trustfly_DisturbanceWrench& m) {
    return seen(inputs_.accept(m), inputs_.wrenches_refused(), m.step, "disturbance");
  }
  /// After each step: logs the crash once.
  void after_step(const sim::PlantRole& plant) {
    if (crash_logged_ || !plant.plant().crash()) return;
    crash_logged_ = true;
    spdlog::warn("{}", sim::crash_text(*plant.plant().crash()));
  }
  /// "; refused ..." when something was refused, else "".
  std::string refusals() const {
    if (inputs_.commands_refused() + inputs_.wrenches_refused() == 0) return "";
    return fmt::format("; refused {} commands, {} disturbances", inputs_.commands_refused(),
                       inputs_.wrenches_refused());
  }

 private:
  bool seen(bool accepted, std::uint64_t count, std::uint64_t step, const char* what) {
    if (accepted || (count & (count - 1)) != 0) return accepted;
    spdlog::warn("step {}: {} refused (not finite or out of range), treated as lost; {} so far", step, what, count);
    node_.running(node_.common().mode + refusals());
    return false;
  }
  bridge::PlantInputs inputs_;
  service::Node& node_;
  bool crash_logged_ = false;
};

}  // namespace tf::plant
