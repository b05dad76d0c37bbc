#include "tf/service/step_messages.hpp"

namespace tf::service {

trustfly_ControllerStatus controller_status_message(const bridge::Stamp& stamp, const sim::ControllerRole& role,
                                                    const bridge::ActuatorCommand& command, bool external_reference) {
  trustfly_ControllerStatus m{};
  bridge::write_stamp(stamp, m);
  bridge::copy_bounded(role.name(), m.controller_id, "ControllerStatus.controller_id");
  m.mode = command.mode;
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
      bridge::copy_bounded(ls.last_reject_reason(), m.last_reject_reason, "ControllerStatus.last_reject_reason");
  }
  return m;
}

trustfly_EsnWeightSnapshot esn_snapshot_message(const bridge::Stamp& stamp, const esn::Learner& learner,
                                                std::vector<double>& weights) {
  trustfly_EsnWeightSnapshot m{};
  bridge::write_stamp(stamp, m);
  const auto w = learner.weights_rowmajor();
  weights.assign(w.begin(), w.end());
  m.version = learner.version();
  m.trained_through_step = learner.trained_through_step();
  m.reservoir_fingerprint = learner.fingerprint();
  m.feature_count = static_cast<std::uint32_t>(learner.feature_count());
  m.output_count = static_cast<std::uint32_t>(learner.output_count());
  m.readout_weights_rowmajor._length = m.readout_weights_rowmajor._maximum = static_cast<std::uint32_t>(weights.size());
  m.readout_weights_rowmajor._buffer = weights.data();
  m.readout_weights_rowmajor._release = false;
  const esn::TrainReport& report = learner.last_train_report();
  m.window_samples = static_cast<std::uint32_t>(report.samples);
  m.train_residual_rms = report.residual_rms;
  m.condition_number = report.condition_number;
  m.train_time_s = 0.0;
  return m;
}

trustfly_ResidualEstimate residual_message(const bridge::Stamp& stamp, const ResidualOfStep& r) {
  trustfly_ResidualEstimate m{};
  bridge::write_stamp(stamp, m);
  for (int i = 0; i < 3; ++i) {
    m.force_estimate_ned_N[i] = r.prediction[i];
    m.torque_estimate_body_Nm[i] = r.prediction[3 + i];
    m.force_label_ned_N[i] = r.label[i];
    m.torque_label_body_Nm[i] = r.label[3 + i];
  }
  m.label_valid = r.label_valid;
  m.snapshot_version = r.snapshot_version;
  return m;
}

}  // namespace tf::service
