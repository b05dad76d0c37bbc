#include "tf/esn/compensator.hpp"

#include <stdexcept>

#include "validation.hpp"

namespace tf::esn {

namespace {
const ReservoirConfig& checked(const ReservoirConfig& config) {
  detail::require_int("reservoir.input_count (the quadrotor input u = [p_z, v, eta, w])", config.input_count,
                      kQuadrotorInputCount, kQuadrotorInputCount);
  return config;
}
}  // namespace

Compensator::Compensator(const ReservoirConfig& reservoir)
    : reservoir_(checked(reservoir)),
      input_(Eigen::VectorXd::Zero(kQuadrotorInputCount)),
      weights_(ReadoutMatrix::Zero(kQuadrotorOutputCount, reservoir_.feature_count())) {}

const CompensatorOutput& Compensator::step(const StateSample& state) {
  output_.step = state.step;
  if (!all_finite(state)) {
    output_.valid = false;
    return output_;
  }
  encode_input(state, input_);
  reservoir_.update(input_);
  const Wrench6 y = predict();
  output_.force_ned_N = y.head<3>();
  output_.torque_body_Nm = y.tail<3>();
  output_.valid = has_weights_;
  output_.version = has_weights_ ? applied_version_ : 0;
  return output_;
}

Wrench6 Compensator::predict() const {
  if (!has_weights_) {
    return Wrench6::Zero();
  }
  Wrench6 y;
  y.noalias() = weights_ * reservoir_.features();
  return y;
}

LocalReadout Compensator::local_readout() const {
  LocalReadout local;
  local.reservoir_fingerprint = reservoir_.fingerprint();
  local.feature_count = static_cast<std::uint32_t>(reservoir_.feature_count());
  local.output_count = static_cast<std::uint32_t>(kQuadrotorOutputCount);
  local.last_applied_version = version_floor_;
  return local;
}

SnapshotVerdict Compensator::offer(const SnapshotView& snapshot, const SnapshotLimits& limits,
                                   const SnapshotAge& age) {
  const SnapshotVerdict verdict = validate_snapshot(snapshot, local_readout(), limits, age);
  if (verdict.accepted()) {
    load_weights(snapshot.weights_rowmajor, snapshot.version, snapshot.trained_through_step);
  }
  return verdict;
}

void Compensator::load_weights(std::span<const double> weights_rowmajor, std::uint64_t version,
                               std::uint64_t trained_through_step) {
  if (weights_rowmajor.size() != static_cast<std::size_t>(weights_.size())) {
    throw std::invalid_argument("Compensator::load_weights: expected 6 x feature_count weights");
  }
  weights_ = Eigen::Map<const ReadoutMatrix>(weights_rowmajor.data(), weights_.rows(), weights_.cols());
  has_weights_ = true;
  applied_version_ = version;
  version_floor_ = version;
  applied_trained_through_step_ = trained_through_step;
}

void Compensator::clear_weights() {
  weights_.setZero();
  has_weights_ = false;
}

void Compensator::reset_reservoir() { reservoir_.reset(); }

}  // namespace tf::esn
