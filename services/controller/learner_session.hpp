#pragma once
// The controller's side of a trustfly-learner process: its streams (with the QoS its
// writers use), the adoption of its participant, and what has arrived from it. Reports
// feed the LearnerLink; snapshots are checked and, if valid, offered to the learning
// controller for its next update. Allocation-free on our side per step.
#include <cstdint>
#include <optional>

#include "learner_adoption.hpp"
#include "learner_link.hpp"
#include "residual_reports.hpp"
#include "snapshot_receiver.hpp"
#include "tf/service/node.hpp"
#include "tf/sim/learning_controller.hpp"

namespace tf::controller {

class LearnerSession {
 public:
  /// `sync`: the controller waits for the learner's answer to each state (lockstep).
  /// `silence_steps`: real time, how far the reports may lag (LearnerLink).
  LearnerSession(service::Node& node, sim::LearningController& learning, bool sync, std::uint64_t silence_steps);

  /// Takes the reports and snapshots that have arrived.
  void take();
  /// Synchronous mode: the learner's answer to state `step` is in, or the learner is
  /// lost (the adopted learner's heartbeat gone): the controller may answer the state.
  bool answered(std::uint64_t step) const { return link_.caught_up_with(step) || lost(); }
  /// The synchronous wait for the answer to a state ran out: the learner counts as lost.
  void on_wait_timeout() { link_.on_wait_timeout(); }
  /// Whether the learner's weights may be used at `step`.
  bool alive(std::uint64_t step) { return link_.alive(step, adoption_.learner_alive(), adoption_.ever_adopted()); }
  /// Why the learner counts as lost.
  const char* lost_reason() const { return link_.reason(); }
  /// Synchronous mode: the learner's reports and snapshots start a step too.
  void wake(service::Node& node);

  const SnapshotReceiver& snapshots() const { return snapshots_; }
  const LearnerAdoption& adoption() const { return adoption_; }
  /// The adopted learner's reports; null when not subscribed (asynchronous lockstep).
  const ResidualReports* reports() const { return residuals_ ? &*residuals_ : nullptr; }

 private:
  bool lost() const { return adoption_.ever_adopted() && !adoption_.learner_alive(); }

  sim::LearningController& learning_;
  SnapshotReceiver snapshots_;
  LearnerAdoption adoption_;  // whose snapshots are genuine
  std::optional<ResidualReports> residuals_;  // the adopted learner's only
  LearnerLink link_;
  // A learner restarted by its supervisor has new writers and counts versions from 1.
  dds_instance_handle_t report_writer_ = 0, snapshot_writer_ = 0;
};

}  // namespace tf::controller
