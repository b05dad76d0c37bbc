#include "tf/esn/learner.hpp"

#include "validation.hpp"

namespace tf::esn {

void LearnerConfig::validate() const {
  reservoir.validate();
  readout.validate();
  model.validate();
  detail::require_int("reservoir.input_count (the quadrotor input u = [p_z, v, eta, w])", reservoir.input_count,
                      kQuadrotorInputCount, kQuadrotorInputCount);
}

namespace {
const LearnerConfig& validated(const LearnerConfig& config) {
  config.validate();
  return config;
}
}  // namespace

Learner::Learner(const LearnerConfig& config)
    : config_(validated(config)),
      reservoir_(config_.reservoir),
      label_maker_(config_.model),
      ridge_(reservoir_.feature_count(), kQuadrotorOutputCount, config_.readout),
      input_(Eigen::VectorXd::Zero(kQuadrotorInputCount)) {}

void Learner::reset() {
  reservoir_.reset();
  label_maker_.reset();
  ridge_.clear();
  features_valid_ = false;
  has_readout_ = false;
  trained_through_step_ = 0;
  result_ = LearnerStepResult{};
}

void Learner::restart_sequence() {
  reservoir_.reset();
  label_maker_.reset();
  features_valid_ = false;
}

SnapshotView Learner::snapshot_view() const {
  SnapshotView view;
  view.version = version_;
  view.trained_through_step = trained_through_step_;
  view.reservoir_fingerprint = fingerprint();
  view.feature_count = static_cast<std::uint32_t>(feature_count());
  view.output_count = static_cast<std::uint32_t>(output_count());
  view.weights_rowmajor = weights_rowmajor();
  return view;
}

Wrench6 Learner::predict() const {
  if (!has_readout_) {
    return Wrench6::Zero();
  }
  Wrench6 y;
  y.noalias() = ridge_.weights() * reservoir_.features();
  return y;
}

const LearnerStepResult& Learner::step(const StateSample& state, const AppliedWrench& applied_over_previous_interval) {
  result_.step = state.step;
  result_.input_accepted = all_finite(state);
  result_.sample_stored = false;
  result_.trained = false;
  if (!result_.input_accepted) {
    label_maker_.reset();
    features_valid_ = false;
    result_.label = LabelResult{};
  } else {
    // 1. Label of the previous step (5.5).
    result_.label = label_maker_.push(state, applied_over_previous_interval);
    // 2. The reservoir still holds the features of the previous sample: pair them with
    //    that sample's label, unless they are still in the washout.
    if (result_.label.valid && features_valid_ && features_step_ == result_.label.step &&
        reservoir_.washed_out()) {
      ridge_.push(reservoir_.features(), result_.label.label, result_.label.step);
      result_.sample_stored = true;
      // 3. Retrain on the whole window (5.3).
      if (ridge_.ready()) {
        const TrainReport& report = ridge_.train();
        if (report.solved) {
          ++version_;
          has_readout_ = true;
          trained_through_step_ = report.trained_through_step;
          result_.trained = true;
        }
      }
    }
    // 4. Drive the reservoir with u[k] (5.12b).
    encode_input(state, input_);
    reservoir_.update(input_);
    features_step_ = state.step;
    features_valid_ = true;
  }
  result_.version = version_;
  result_.prediction_valid = has_readout_;
  result_.prediction = predict();
  return result_;
}

}  // namespace tf::esn
