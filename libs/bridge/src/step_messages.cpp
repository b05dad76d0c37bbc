#include "tf/bridge/step_messages.hpp"

#include <cstring>
#include <type_traits>

#include "tf/bridge/snapshot.hpp"

namespace tf::bridge {

trustfly_ControllerStatus controller_status_message(const Stamp& stamp, const sim::ControllerRole& role,
                                                    const ActuatorCommand& command, bool external_reference) {
  trustfly_ControllerStatus m{};
  write_stamp(stamp, m);
  copy_bounded(role.name(), m.controller_id, "ControllerStatus.controller_id");
  m.mode = to_message(command.mode);
  m.external_reference_active = external_reference;
  m.thrust_saturated = role.allocation().thrust_clamped;
  m.torque_saturated = role.allocation().roll_pitch_scale < 1.0 || role.allocation().yaw_scale < 1.0;
  if (const auto* s = role.status()) {
    for (int i = 0; i < 3; ++i) {
      m.position_error_ned_m[i] = s->position_error_ned_m[i];
      m.velocity_error_ned_mps[i] = s->velocity_error_ned_mps[i];
      m.attitude_error_rad[i] = s->attitude_error_rad[i];
      m.angular_velocity_error_body_radps[i] = s->angular_velocity_error_body_radps[i];
    }
    m.mass_estimate_kg = s->mass_estimate_kg;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m.inertia_estimate_kgm2_rowmajor[3 * r + c] = s->inertia_estimate_kgm2(r, c);
  }
  if (const auto* learning = role.learning()) {
    const sim::LearningStatus& ls = learning->learning_status();
    m.snapshot_version_applied = ls.compensating ? ls.applied_version : 0;
    m.snapshots_applied = static_cast<std::uint32_t>(ls.snapshots_applied);
    m.snapshots_rejected = static_cast<std::uint32_t>(ls.snapshots_rejected);
    if (ls.snapshots_rejected > 0)
      copy_bounded(ls.last_reject_reason(), m.last_reject_reason, "ControllerStatus.last_reject_reason");
  }
  return m;
}

void fill_setpoint_status(trustfly_ControllerStatus& m, const sim::SetpointCounters& c, bool reference_failsafe) {
  static_assert(control::kSetpointRejectCount <= std::extent_v<decltype(m.setpoints_rejected_by_reason)>,
                "ControllerStatus.setpoints_rejected_by_reason has a slot per reason");
  m.setpoints_accepted = c.accepted;
  m.setpoints_rejected = c.rejected;
  m.setpoints_shaped = c.shaped;
  for (std::size_t i = 0; i < c.by_reason.size(); ++i) m.setpoints_rejected_by_reason[i] = c.by_reason[i];
  // The reason text is built to fit (describe() truncates to the 64-byte buffer).
  static_assert(sizeof m.last_setpoint_reject_reason == std::tuple_size_v<decltype(c.last_reason)>);
  std::memcpy(m.last_setpoint_reject_reason, c.last_reason.data(), c.last_reason.size());
  m.reference_failsafe_active = reference_failsafe;
}

trustfly_EsnWeightSnapshot esn_snapshot_message(const Stamp& stamp, const esn::Learner& learner,
                                                std::vector<double>& weights) {
  const auto w = learner.weights_rowmajor();
  weights.assign(w.begin(), w.end());
  esn::SnapshotView view = learner.snapshot_view();
  view.weights_rowmajor = weights;  // the caller's copy outlives the learner's next retrain
  const esn::TrainReport& report = learner.last_train_report();
  // train_time_s 0: a wall time would make two logs of the same run differ.
  const SnapshotStats stats{static_cast<std::uint32_t>(report.samples), report.residual_rms,
                                    report.condition_number, 0.0};
  return to_message(stamp, view, stats);  // the learner service's own message
}

trustfly_ResidualEstimate residual_message(const Stamp& stamp, const ResidualOfStep& r) { return to_message(stamp, r); }

}  // namespace tf::bridge
