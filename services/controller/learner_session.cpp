#include "learner_session.hpp"

#include <spdlog/spdlog.h>

namespace tf::controller {
namespace {

dds::QosOverrides weights_qos(bool realtime) {
  dds::QosOverrides q;
  if (!realtime) q.deadline = std::chrono::nanoseconds(0);
  return q;
}
dds::QosOverrides residual_qos(bool realtime) {
  dds::QosOverrides q = service::lockstep_qos();
  if (realtime) {
    q.deadline.reset();
    q.history_depth.reset();
  }
  return q;
}

}  // namespace

LearnerSession::LearnerSession(service::Node& node, sim::LearningController& learning, bool sync,
                               std::uint64_t silence_steps)
    : learning_(learning),
      snapshots_(node.participant(), weights_qos(node.realtime()), learning.compensator().local_readout().feature_count,
                 learning.compensator().local_readout().output_count),
      adoption_(node.participant(), node.spec().vehicle_id),
      link_(node.realtime() ? silence_steps : 0) {
  // The residual reports tell a synchronous controller what to wait for, and a real-time
  // one whether the learner keeps up. An asynchronous lockstep controller uses neither
  // (the learner's liveliness is its heartbeat's), so it does not subscribe: one
  // sample per step less to receive on the controller's core.
  if (sync || node.realtime())
    residuals_.emplace(node.participant(), residual_qos(node.realtime()));
}

void LearnerSession::wake(service::Node& node) {
  if (residuals_) node.wake_on(residuals_->reader());
  node.wake_on(snapshots_.reader());
}

void LearnerSession::take() {
  if (adoption_.poll()) {
    snapshots_.adopt(adoption_.learner());
    if (residuals_) residuals_->adopt(adoption_.learner());
  }
  if (residuals_) residuals_->take_each([&](const trustfly_ResidualEstimate& r, const dds_sample_info_t& info) {
    if (info.publication_handle != report_writer_) {
      if (report_writer_ != 0) {
        spdlog::info("step {}: reports from a new learner run", r.step);
        link_.on_new_report_writer();
      }
      report_writer_ = info.publication_handle;
    }
    link_.on_report(r.step, r.snapshot_version);
  });
  snapshots_.take_each(
      [&](const esn::SnapshotView& view, const bridge::SnapshotStats&) {
        if (snapshots_.writer_of_last_snapshot() != snapshot_writer_) {
          if (snapshot_writer_ != 0) {
            link_.on_new_snapshot_writer();
            learning_.begin_new_learner_run();
          }
          snapshot_writer_ = snapshots_.writer_of_last_snapshot();
        }
        link_.on_snapshot(view.version);
        const esn::SnapshotVerdict verdict = learning_.offer_snapshot(view);
        if (!verdict.accepted()) spdlog::warn("snapshot v{} rejected: {}", view.version, esn::describe(verdict));
      },
      [&](esn::SnapshotDecision refused) {
        learning_.count_refused_snapshot(refused);
        spdlog::warn("snapshot of the learner refused before decoding: {}", esn::to_string(refused));
      });
}

}  // namespace tf::controller
