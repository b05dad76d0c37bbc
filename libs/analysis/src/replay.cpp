#include "tf/analysis/replay.hpp"

#include <cstdio>
#include <string>

namespace tf::analysis {

std::string hex_fingerprint(std::uint64_t fingerprint) {
  char text[24];
  std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(fingerprint));
  return text;
}

void check_fingerprint(const FlightLog& log, const esn::DeepReservoir& reservoir) {
  if (log.snapshots.empty()) {
    throw std::runtime_error(log.source +
                             ": trustfly/learner/esn_weights: no snapshots (was the flight flown with an esn controller?)");
  }
  for (const LoggedSnapshot& s : log.snapshots) {
    if (s.reservoir_fingerprint != reservoir.fingerprint()) {
      throw FingerprintMismatch(log.source + ": trustfly/learner/esn_weights at step " + std::to_string(s.step) +
                                ": reservoir_fingerprint " + hex_fingerprint(s.reservoir_fingerprint) +
                                " differs from the reservoir rebuilt from the scenario's ESN configuration (" +
                                hex_fingerprint(reservoir.fingerprint()) + ")");
    }
    if (s.feature_count != reservoir.feature_count()) {
      throw FingerprintMismatch(log.source + ": trustfly/learner/esn_weights at step " + std::to_string(s.step) +
                                ": feature_count " + std::to_string(s.feature_count) + " differs from the reservoir's " +
                                std::to_string(reservoir.feature_count()));
    }
  }
}

Eigen::MatrixXd reservoir_inputs(const FlightLog& log) {
  Eigen::MatrixXd u(esn::kQuadrotorInputCount, static_cast<Eigen::Index>(log.measured.size()));
  for (std::size_t k = 0; k < log.measured.size(); ++k) {
    const esn::StateSample& s = log.measured[k];
    if (!esn::all_finite(s)) {
      throw std::runtime_error(log.source + ": trustfly/state/measured at step " + std::to_string(s.step) +
                               ": expected a finite state");
    }
    esn::encode_input(s, u.col(static_cast<Eigen::Index>(k)));
  }
  return u;
}

std::vector<Eigen::MatrixXd> layer_states(const esn::DeepReservoir& reservoir, const Eigen::MatrixXd& inputs) {
  esn::DeepReservoir run = reservoir;
  run.reset();
  std::vector<Eigen::MatrixXd> states;
  for (int l = 0; l < run.layer_count(); ++l) states.emplace_back(inputs.cols(), run.units_per_layer());
  for (Eigen::Index k = 0; k < inputs.cols(); ++k) {
    run.update(inputs.col(k));
    for (int l = 0; l < run.layer_count(); ++l) {
      states[static_cast<std::size_t>(l)].row(k) = run.layer_state(l).transpose();
    }
  }
  return states;
}

ReadoutSeries readout_series(const FlightLog& log) {
  ReadoutSeries r;
  if (log.snapshots.empty()) return r;
  const auto columns = static_cast<Eigen::Index>(log.snapshots.front().weights_rowmajor.size());
  r.rows.resize(static_cast<Eigen::Index>(log.snapshots.size()), columns);
  for (std::size_t i = 0; i < log.snapshots.size(); ++i) {
    const LoggedSnapshot& s = log.snapshots[i];
    r.rows.row(static_cast<Eigen::Index>(i)) = Eigen::Map<const Eigen::RowVectorXd>(s.weights_rowmajor.data(), columns);
    r.step.push_back(s.step);
    r.version.push_back(s.version);
    r.sim_time_s.push_back(s.sim_time_s);
  }
  return r;
}

}  // namespace tf::analysis
