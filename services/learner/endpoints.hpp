#pragma once
// The learner's topics: it reads the measured (or estimated) states and the commands, writes the
// readout snapshots and the residual reports.
#include <spdlog/spdlog.h>

#include "tf/service/node.hpp"
#include "tf/sim/estimator_role.hpp"

namespace tf::learner {

struct LearnerEndpoints {
  /// One vehicle's endpoints: `spec` is its scenario. `state_filter` and
  /// `command_filter` (optional) are set on the readers' topics: a learner serving several
  /// vehicles on one participant scopes each vehicle's readers with them.
  LearnerEndpoints(const service::Node& node, const sim::ScenarioSpec& spec,
                   const dds_topic_filter* state_filter = nullptr, const dds_topic_filter* command_filter = nullptr)
      : states(node.participant(), dds::topic_spec(sim::flown_state_topic_id(spec.state_source)), node.stream_qos(),
               state_filter),
        commands(node.participant(), dds::topic_spec("actuator_command"), node.stream_qos(), command_filter),
        weights(node.participant(), dds::topic_spec("esn_weights"), node.step_writer_qos(weights_qos(node))),
        residuals(node.participant(), dds::topic_spec("residual_estimate"), node.step_writer_qos(residual_qos(node))) {}

  // Lockstep: keep every sample and serve the first ones to late joiners, no deadlines (a
  // logger whose match with this writer completes after the first retrains still records
  // every snapshot). Real time: the table (newest snapshot, 1 s deadline; a residual stream
  // without deadline), never blocking on a slow reader.
  static dds::QosOverrides weights_qos(const service::Node& node) {
    if (!node.realtime()) return service::lockstep_qos();
    dds::QosOverrides q;
    q.max_blocking = std::chrono::milliseconds(1);
    return q;
  }
  static dds::QosOverrides residual_qos(const service::Node& node) {
    dds::QosOverrides q = service::lockstep_qos();
    if (node.realtime()) {
      q.max_blocking = std::chrono::milliseconds(1);
      q.deadline.reset();
      q.history_depth.reset();
    }
    return q;
  }

  // READY once we hear the plant. Nothing is lost if its writer learns of our reader a
  // moment later: the lockstep streams serve their first steps to late joiners
  // (service::lockstep_qos), and a real-time learner starts with whatever comes.
  /// `plants`: how many plants' writers to wait for (a shared learner's readers match
  /// every served vehicle's plant; the filter is on the samples, not the match).
  void wait_for_peers(std::chrono::nanoseconds timeout, std::uint32_t plants = 1) {
    if (!states.wait_for_writers(plants, timeout))
      throw std::runtime_error("no writer of '" + std::string(states.spec().name) + "' appeared within the peer timeout");
    // An asynchronous lockstep controller reads the snapshots only, not the reports.
    if (!weights.wait_for_readers(1, timeout)) spdlog::warn("nobody reads the snapshots yet; training anyway");
  }

  dds::Reader<trustfly_VehicleState> states;
  dds::Reader<trustfly_ActuatorCommand> commands;
  dds::Writer<trustfly_EsnWeightSnapshot> weights;
  dds::Writer<trustfly_ResidualEstimate> residuals;
};

}  // namespace tf::learner
