#pragma once
// The controller's view of a trustfly-learner: what it last heard (residual reports,
// announced readout versions) and whether it is still there. The learner counts as lost
// when the adopted learner is no longer alive (LearnerAdoption::learner_alive: its
// heartbeats, not any writer's liveliness) after one was adopted, when the
// synchronous mode waited in vain for it, or (real time) when it has not reported the
// previous `silence_steps` control steps. A new report revives it; the learning
// controller's hysteresis then decides when its weights are used again.
#include <cstdint>

namespace tf::controller {

class LearnerLink {
 public:
  /// silence_steps: in real time, reports may lag the control step by this many steps
  /// before the learner is declared lost; 0 disables the rule (lockstep).
  explicit LearnerLink(std::uint64_t silence_steps) : silence_steps_(silence_steps) {}

  /// The learner's report of step `step` (it consumed that state), naming its newest
  /// readout version.
  void on_report(std::uint64_t step, std::uint64_t announced_version) {
    if (!heard_ || step > newest_report_step_) newest_report_step_ = step;
    if (announced_version > announced_version_) announced_version_ = announced_version;
    heard_ = true;
    timed_out_ = false;
  }
  void on_snapshot(std::uint64_t version) {
    if (version > received_version_) received_version_ = version;
  }
  /// A new learner run (restarted: new DDS writers) numbers its readouts from 1 again.
  /// Called when the writer of the reports, resp. of the snapshots, changes.
  void on_new_report_writer() {
    announced_version_ = 0;
    newest_report_step_ = 0;
    heard_ = false;
  }
  void on_new_snapshot_writer() { received_version_ = 0; }

  /// The synchronous wait gave up: lost until the next report.
  void on_wait_timeout() { timed_out_ = true; }

  /// Synchronous mode: true once everything the learner published after consuming the
  /// state of `step` is in (its report of that step, and the snapshot it announced).
  bool caught_up_with(std::uint64_t step) const {
    return heard_ && newest_report_step_ >= step && received_version_ >= announced_version_;
  }

  /// Judged at control step `step`; `adopted_alive` and `ever_adopted` from
  /// LearnerAdoption. Sets reason() when lost.
  bool alive(std::uint64_t step, bool adopted_alive, bool ever_adopted) {
    if (ever_adopted && !adopted_alive) {
      reason_ = "learner liveliness lost";
      return false;
    }
    if (timed_out_) {
      reason_ = "no report from the learner within the peer timeout";
      return false;
    }
    if (silence_steps_ > 0 && heard_ && step > newest_report_step_ + silence_steps_) {
      reason_ = "learner silent (no report of the previous control steps)";
      return false;
    }
    return true;
  }
  /// Fixed text (no allocation in the control step).
  const char* reason() const { return reason_; }

 private:
  std::uint64_t silence_steps_;
  bool heard_ = false;
  bool timed_out_ = false;
  std::uint64_t newest_report_step_ = 0;
  std::uint64_t announced_version_ = 0;
  std::uint64_t received_version_ = 0;
  const char* reason_ = "";
};

}  // namespace tf::controller
