#pragma once
// Learning-based control (thesis 5.10-5.12, Algorithm 2): a base controller (nominal
// (5.6-5.9) for `esn`, adaptive Ch. 4 for `adaptive+esn`) augmented by the disturbance
// estimate of an online-trained deep ESN.
//
// One update at step k (synchronous mode, the embedded runner):
//   1. Learner::step(x[k], wrench applied over [k-1, k])      Algorithm 2: label k-1
//      (5.5) with the vehicle's nominal m, J, T_s; window; retrain -> readout trained
//      through k-1
//   2. if it retrained: offer that snapshot (validate_snapshot: fingerprint, sizes,
//      finiteness, norm, version, age) to the Compensator; rejected ones are counted and
//      never applied
//   3. Compensator::step(x[k]) -> [f_a_hat; tau_a_hat][k] = W_out phi(u[0..k])   (5.12)
//      with the newest accepted weights; weights older than the staleness limit are
//      not used (the base controller then flies uncompensated)
//   4. clip to the envelope, base.set_compensation(), base.update(x[k], ref[k])   (5.10-5.11)
// so the weights used at step k were trained through step k-1. The DDS version will
// feed step 2 from a learner service instead (offer_snapshot(), asynchronous mode).
//
// "Applied" wrench: what the rotors were commanded to produce after allocation
// (ControllerRole reports it through record_applied()); without a report the base
// controller's own output of the previous step is used.
//
// update() allocates nothing after construction.
#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "tf/control/controller.hpp"
#include "tf/dynamics/vehicle_params.hpp"
#include "tf/esn/compensator.hpp"
#include "tf/esn/learner.hpp"
#include "tf/esn/snapshot_validation.hpp"

namespace tf::sim {

/// Everything of the learning controller except the base law. The reservoir seed is
/// the run's (learner_seed(run_seed)), set by the controller factory.
struct LearningControllerParams {
  esn::ReservoirConfig reservoir;  ///< Table 5.1 by default
  esn::ReadoutConfig readout;      ///< N_b = 20, lambda = 0.1 by default
  /// Nominal m, J, g and T_s (the control period) of the labels (5.5).
  esn::NominalModel model;
  /// |W_out|_F limit (limits.max_weight_norm).
  double max_weight_norm = 1e4;
  /// Largest age, in control steps, of the weights in use: a snapshot older than this
  /// is rejected, and held weights older than this are no longer applied
  /// (limits.max_staleness_steps). Synchronous mode delivers age 1.
  std::uint64_t max_staleness_steps = 5;
  /// |f_a_hat_i| <= force_envelope_N[i] per NED axis, N (limits.force_envelope_N).
  Eigen::Vector3d force_envelope_N = Eigen::Vector3d::Constant(10.0);
  /// |tau_a_hat_i| <= torque_envelope_Nm[i] per body axis, N m (limits.torque_envelope_Nm).
  Eigen::Vector3d torque_envelope_Nm = Eigen::Vector3d::Constant(5.0);

  /// Table 5.1 network, the vehicle's nominal m, J, g and T_s = control_period_s for the
  /// labels, and envelopes scaled to the vehicle: force 0.5 m g per NED axis (half the
  /// weight: far above any residual the base law can fly with), torque l m g per body
  /// axis (the weight on one arm). Reservoir seed left at its default.
  static LearningControllerParams for_vehicle(const dynamics::VehicleParams& vehicle, double control_period_s);

  /// Validates the ESN parts and the limits; throws std::invalid_argument naming the
  /// field and the expected range.
  void validate() const;
};

/// What the services publish about the learning loop, updated by every update().
struct LearningStatus {
  std::uint64_t step = 0;  ///< index of the last update (0-based)
  /// Version / trained-through step of the weights in use (0 / 0: none yet).
  std::uint64_t applied_version = 0;
  std::uint64_t applied_trained_through_step = 0;
  std::uint64_t snapshots_applied = 0;
  std::uint64_t snapshots_rejected = 0;
  /// Reason of the latest rejection (kAccept: none so far) and the step it happened.
  esn::SnapshotDecision last_reject = esn::SnapshotDecision::kAccept;
  std::uint64_t last_reject_step = 0;
  const char* last_reject_reason() const { return esn::to_string(last_reject); }
  /// The compensation handed to the base controller this step (clipped), and the raw
  /// ESN estimate before clipping.
  control::DisturbanceCompensation compensation;
  control::DisturbanceCompensation estimate;
  bool compensating = false;     ///< weights were in use this step
  bool weights_expired = false;  ///< weights held but older than the staleness limit
  bool force_clipped = false;
  bool torque_clipped = false;

  // The learner of this step (Algorithm 2).
  std::uint64_t learner_version = 0;  ///< newest readout version trained
  bool label_valid = false;           ///< a label (5.5) was made this step
  std::uint64_t label_step = 0;       ///< the step the label belongs to (this step - 1)
  esn::Wrench6 label = esn::Wrench6::Zero();
  bool prediction_valid = false;
  esn::Wrench6 prediction = esn::Wrench6::Zero();  ///< learner's y[k], unclipped
  double train_residual_rms = 0.0;                 ///< of the latest retrain
};

class LearningController final : public control::Controller {
 public:
  /// Takes ownership of the base law; validates params (std::invalid_argument).
  LearningController(std::unique_ptr<control::Controller> base, const LearningControllerParams& params);

  dynamics::ThrustTorque update(const dynamics::RigidBodyState& state, const control::ReferencePoint& reference,
                                double dt_s) override;
  /// The base controller's status (its errors and estimates; the compensated f_u).
  const control::ControllerStatus& status() const override { return base_->status(); }
  /// An extra feed-forward added to the (clipped) ESN estimate, e.g. a known payload;
  /// zero by default.
  void set_compensation(const control::DisturbanceCompensation& compensation) override {
    external_ = compensation;
  }
  /// Base law, learner and compensator back to their initial state; counters to zero.
  /// Readout versions keep increasing, so weights from before the reset are refused.
  void reset() override;

  /// The wrench actually commanded after allocation at the last update: it acts over
  /// the interval until the next update and enters that update's label.
  void record_applied(const dynamics::ThrustTorque& applied);

  /// Validates a snapshot from an external learner against the compensator's reservoir
  /// and the limits, at the current step; on acceptance its weights are used from the
  /// next update on. Counted like the in-process ones. Allocation-free.
  esn::SnapshotVerdict offer_snapshot(const esn::SnapshotView& snapshot);

  const LearningStatus& learning_status() const { return status_; }
  const esn::Learner& learner() const { return learner_; }
  const esn::Compensator& compensator() const { return compensator_; }
  const control::Controller& base() const { return *base_; }
  const LearningControllerParams& params() const { return params_; }

 private:
  esn::StateSample sample_of(const dynamics::RigidBodyState& state) const;
  control::DisturbanceCompensation clipped(const esn::CompensatorOutput& estimate);

  LearningControllerParams params_;
  esn::SnapshotLimits limits_;
  std::unique_ptr<control::Controller> base_;
  esn::Learner learner_;
  esn::Compensator compensator_;
  control::DisturbanceCompensation external_;
  /// Wrench held since the last update (reported or, failing that, the base output).
  esn::AppliedWrench applied_;
  std::uint64_t next_step_ = 0;
  LearningStatus status_;
};

}  // namespace tf::sim
