#include "tf/bridge/snapshot.hpp"

namespace tf::bridge {

trustfly_EsnWeightSnapshot to_message(const Stamp& stamp, const esn::SnapshotView& snapshot,
                                      const SnapshotStats& stats) {
  trustfly_EsnWeightSnapshot m{};
  write_stamp(stamp, m);
  m.version = snapshot.version;
  m.trained_through_step = snapshot.trained_through_step;
  m.reservoir_fingerprint = snapshot.reservoir_fingerprint;
  m.feature_count = snapshot.feature_count;
  m.output_count = snapshot.output_count;
  const auto n = static_cast<std::uint32_t>(snapshot.weights_rowmajor.size());
  m.readout_weights_rowmajor._maximum = n;
  m.readout_weights_rowmajor._length = n;
  // The writer only reads the buffer (serialisation); _release = false: not ours to free.
  m.readout_weights_rowmajor._buffer = const_cast<double*>(snapshot.weights_rowmajor.data());
  m.readout_weights_rowmajor._release = false;
  m.window_samples = stats.window_samples;
  m.train_residual_rms = stats.train_residual_rms;
  m.condition_number = stats.condition_number;
  m.train_time_s = stats.train_time_s;
  return m;
}

esn::SnapshotView snapshot_view(const trustfly_EsnWeightSnapshot& m) {
  esn::SnapshotView v;
  v.version = m.version;
  v.trained_through_step = m.trained_through_step;
  v.reservoir_fingerprint = m.reservoir_fingerprint;
  v.feature_count = m.feature_count;
  v.output_count = m.output_count;
  v.weights_rowmajor = {m.readout_weights_rowmajor._buffer, m.readout_weights_rowmajor._length};
  return v;
}

SnapshotStats snapshot_stats(const trustfly_EsnWeightSnapshot& m) {
  return SnapshotStats{m.window_samples, m.train_residual_rms, m.condition_number, m.train_time_s};
}

trustfly_ResidualEstimate to_message(const Stamp& stamp, const ResidualReport& report) {
  trustfly_ResidualEstimate m{};
  write_stamp(stamp, m);
  for (int i = 0; i < 3; ++i) {
    m.force_estimate_ned_N[i] = report.prediction[i];
    m.torque_estimate_body_Nm[i] = report.prediction[3 + i];
    m.force_label_ned_N[i] = report.label[i];
    m.torque_label_body_Nm[i] = report.label[3 + i];
  }
  m.label_valid = report.label_valid;
  m.snapshot_version = report.snapshot_version;
  return m;
}

ResidualReport residual_report(const trustfly_ResidualEstimate& m) {
  ResidualReport r;
  for (int i = 0; i < 3; ++i) {
    r.prediction[i] = m.force_estimate_ned_N[i];
    r.prediction[3 + i] = m.torque_estimate_body_Nm[i];
    r.label[i] = m.force_label_ned_N[i];
    r.label[3 + i] = m.torque_label_body_Nm[i];
  }
  r.label_valid = m.label_valid;
  r.snapshot_version = m.snapshot_version;
  return r;
}

}  // namespace tf::bridge
