#pragma once
// Online residual learning, one step of Algorithm 2 per measured sample:
//
//   sample k (state x[k], wrench held over [k-1, k])
//     1. CalculateLabel: [f_a; tau_a][k-1] from x[k-1], x[k] and the wrench (5.5)
//     2. UpdateBuffer:   push (features of the reservoir driven by u[k-1], label[k-1])
//                        unless those features are still in the washout
//     3. TrainESN:       once the window holds enough pairs, re-solve (5.3) over it;
//                        each successful solve increments version()
//     4. drive the reservoir with u[k] (5.2a, 5.12b) and predict y[k] = W_out features
//
// so the readout published after sample k is trained through step k-1 and the
// prediction for step k uses only data up to step k-1.
//
// step() allocates nothing; everything is sized at construction.
#include <cstdint>
#include <span>

#include <Eigen/Core>

#include "tf/esn/deep_reservoir.hpp"
#include "tf/esn/label_maker.hpp"
#include "tf/esn/quadrotor_io.hpp"
#include "tf/esn/readout_config.hpp"
#include "tf/esn/reservoir_config.hpp"
#include "tf/esn/sliding_ridge.hpp"
#include "tf/esn/snapshot_validation.hpp"
#include "tf/esn/types.hpp"

namespace tf::esn {

struct LearnerConfig {
  ReservoirConfig reservoir;  ///< Table 5.1 by default
  ReadoutConfig readout;      ///< N_b = 20, lambda = 0.1 by default
  NominalModel model;         ///< nominal (m, J, g, T_s) for the labels (5.5)

  /// Validates the parts and requires reservoir.input_count == kQuadrotorInputCount.
  void validate() const;
};

struct LearnerStepResult {
  std::uint64_t step = 0;
  /// False if the sample was not finite: it was ignored (no reservoir update, no label),
  /// and the next sample cannot be labelled either.
  bool input_accepted = false;
  /// Label of step - 1 (5.5); invalid for the first sample or after a gap.
  LabelResult label;
  /// The label and its features went into the window.
  bool sample_stored = false;
  /// The readout was re-solved this step (see Learner::last_train_report()).
  bool trained = false;
  /// A readout exists (trained since construction or the last reset) and `prediction`
  /// was made with it.
  bool prediction_valid = false;
  /// y[step] = [f_a_hat (NED, N); tau_a_hat (body, N m)] from the reservoir state after
  /// this sample and the current readout; zero while there is none.
  Wrench6 prediction = Wrench6::Zero();
  /// Readout version used for `prediction`.
  std::uint64_t version = 0;
};

class Learner {
 public:
  /// Validates the configuration and preallocates everything.
  explicit Learner(const LearnerConfig& config);

  /// One step of Algorithm 2 (see the file comment). `applied_over_previous_interval` is
  /// the wrench the controller held from the previous sample to this one.
  const LearnerStepResult& step(const StateSample& state, const AppliedWrench& applied_over_previous_interval);

  /// Reservoir to zero, buffer and readout cleared. The version counter keeps counting
  /// so versions stay strictly increasing over the learner's lifetime.
  void reset();

  /// A new recording starts: reservoir to zero (its washout again) and no label across
  /// the boundary, but the buffer and readout are kept, so one fit can span several
  /// flights (esn::fit_frozen_readout over a mix of logs).
  void restart_sequence();

  const LearnerConfig& config() const { return config_; }
  const DeepReservoir& reservoir() const { return reservoir_; }
  const SlidingRidge& readout() const { return ridge_; }
  std::uint64_t fingerprint() const { return reservoir_.fingerprint(); }
  int feature_count() const { return reservoir_.feature_count(); }
  int output_count() const { return kQuadrotorOutputCount; }
  /// W_out, 6 x feature_count, row-major (the snapshot layout).
  const ReadoutMatrix& weights() const { return ridge_.weights(); }
  std::span<const double> weights_rowmajor() const {
    return {ridge_.weights().data(), static_cast<std::size_t>(ridge_.weights().size())};
  }
  /// Incremented by every successful retrain; 0 = no readout yet.
  std::uint64_t version() const { return version_; }
  /// Newest labelled step in the window of the current readout.
  std::uint64_t trained_through_step() const { return trained_through_step_; }
  /// The current readout as a snapshot (version, window, fingerprint, sizes, weights);
  /// the weights are a view of this learner's W_out, valid until its next retrain.
  SnapshotView snapshot_view() const;
  /// Report of the latest retrain (solved == false before the first one).
  const TrainReport& last_train_report() const { return ridge_.last_report(); }
  const LearnerStepResult& last_result() const { return result_; }
  /// True once a readout was trained since construction or the last reset().
  bool has_readout() const { return has_readout_; }
  /// W_out times the latest features (zero while !has_readout()).
  Wrench6 predict() const;

 private:
  LearnerConfig config_;
  DeepReservoir reservoir_;
  LabelMaker label_maker_;
  SlidingRidge ridge_;
  Eigen::VectorXd input_;
  /// Step of the sample that last drove the reservoir (its features are current).
  std::uint64_t features_step_ = 0;
  bool features_valid_ = false;
  std::uint64_t version_ = 0;
  bool has_readout_ = false;
  std::uint64_t trained_through_step_ = 0;
  LearnerStepResult result_;
};

}  // namespace tf::esn
