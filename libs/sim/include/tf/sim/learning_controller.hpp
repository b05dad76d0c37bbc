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
// so the weights used at step k were trained through step k-1.
//
// External learner (params.external_learner, the DDS controller with a trustfly-learner
// service): steps 1-2 are not run here. The service offers the learner's snapshots
// through offer_snapshot() before update(); in the synchronous mode it offers, before
// step k, exactly the snapshot the learner trained through k-1, so the sequence of
// offers, hence every command, equals the in-process one.
//
// Fallback (both modes): the base law flies uncompensated when the weights in use are
// older than max_staleness_steps or the service reports the learner lost
// (set_learner_alive(false)). Leaving the fallback needs hysteresis: the learner alive
// and readopt_after_snapshots consecutive accepted snapshots since it began, so a
// learner that flickers does not switch the compensation on and off every step.
//
// "Applied" wrench: what the rotors were commanded to produce after allocation
// (ControllerRole reports it through record_applied()); without a report the base
// controller's own output of the previous step is used.
//
// update() allocates nothing after construction.
#include <array>
#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "tf/control/controller.hpp"
#include "tf/dynamics/vehicle_params.hpp"
#include "tf/esn/compensator.hpp"
#include "tf/esn/learner.hpp"
#include "tf/esn/snapshot_validation.hpp"

namespace tf::sim {

/// The ESN's view of a vehicle state at `step` (its input u = [p_z, v, eta, w] is built
/// from this by esn::encode_input). One conversion for the controller, the learner
/// service and the log tools, so they drive the reservoir with the same numbers.
esn::StateSample esn_state_sample(std::uint64_t step, const dynamics::RigidBodyState& state);
/// The same with the mean measured acceleration over the interval ending at `step`
/// (VehicleState.acceleration_ned_mps2 of the measured stream), for the specific-force
/// labels.
esn::StateSample esn_state_sample(std::uint64_t step, const dynamics::RigidBodyState& state,
                                  const Eigen::Vector3d& measured_acceleration_ned_mps2);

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
  /// Accepted snapshots in a row needed to leave a fallback (limits.readopt_after_snapshots).
  std::uint64_t readopt_after_snapshots = 3;
  /// True: no in-process training; snapshots come only through offer_snapshot() (a
  /// learner service). Not a scenario key: the controller service sets it.
  bool external_learner = false;

  /// Table 5.1 network, the vehicle's nominal m, J, g and T_s = control_period_s for the
  /// labels, and envelopes scaled to the vehicle: force 0.5 m g per NED axis (half the
  /// weight: far above any residual the base law can fly with), torque l m g per body
  /// axis (the weight on one arm). Reservoir seed left at its default.
  static LearningControllerParams for_vehicle(const dynamics::VehicleParams& vehicle, double control_period_s);

  /// Validates the ESN parts and the limits; throws std::invalid_argument naming the
  /// field and the expected range.
  void validate() const;
};

/// Why the base law flies uncompensated although weights exist.
enum class FallbackReason : std::uint8_t {
  kNone,
  kStale,        ///< the weights in use are older than max_staleness_steps
  kLearnerLost,  ///< the service lost the learner (liveliness, silence)
};
const char* to_string(FallbackReason reason);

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
  /// Rejections per reason, indexed by esn::SnapshotDecision (kAccept stays 0).
  std::array<std::uint64_t, esn::kSnapshotDecisionCount> rejected_by_reason{};
  /// The compensation handed to the base controller this step (clipped), and the raw
  /// ESN estimate before clipping.
  control::DisturbanceCompensation compensation;
  control::DisturbanceCompensation estimate;
  bool compensating = false;     ///< weights were in use this step
  bool weights_expired = false;  ///< weights held but older than the staleness limit
  bool force_clipped = false;
  bool torque_clipped = false;
  /// In a fallback (see the file comment); the reason it began; how many began so far;
  /// accepted snapshots in a row since it began.
  bool fallback = false;
  FallbackReason fallback_reason = FallbackReason::kNone;
  std::uint64_t fallbacks = 0;
  std::uint64_t fresh_snapshots_in_fallback = 0;
  /// The version whose weights made this step's compensation; 0 when uncompensated.
  std::uint64_t version_in_use() const { return compensating ? applied_version : 0; }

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
  /// The measured acceleration that comes with the next update()'s state (see
  /// esn_state_sample); zero unless reported.
  void record_measured_acceleration(const Eigen::Vector3d& acceleration_ned_mps2) {
    measured_acceleration_ned_mps2_ = acceleration_ned_mps2;
  }

  /// Validates a snapshot from an external learner against the compensator's reservoir
  /// and the limits, at the current step; on acceptance its weights are used from the
  /// next update on. Counted like the in-process ones. Allocation-free.
  esn::SnapshotVerdict offer_snapshot(const esn::SnapshotView& snapshot);
  /// A snapshot of the learner that the service refused before it could be offered (its
  /// bytes: kOversize, kWrongDimensions, kMalformed): counted as rejected, like an offer
  /// that failed validation. Allocation-free.
  void count_refused_snapshot(esn::SnapshotDecision reason);

  /// The external learner was restarted: its snapshots count versions from 1 again
  /// (Compensator::accept_new_version_sequence); the usual checks and the re-adoption
  /// hysteresis still apply.
  void begin_new_learner_run() { compensator_.accept_new_version_sequence(); }

  /// The service's view of the external learner (liveliness, silence); false starts a
  /// fallback at the next update(). True by default.
  void set_learner_alive(bool alive) { learner_alive_ = alive; }
  bool learner_alive() const { return learner_alive_; }
  /// The index the next update() will have (the number of updates so far, unless set).
  std::uint64_t next_step() const { return next_step_; }
  /// Numbers the next update() `step`. A service counts in the plant's steps, in which
  /// the learner's trained_through_step and hence the snapshot ages are measured; a state
  /// stream that skipped samples, or a state answered twice (the real-time failsafe
  /// repeats the last one), would otherwise shift the count.
  void set_step(std::uint64_t step) { next_step_ = step; }

  const LearningStatus& learning_status() const { return status_; }
  const esn::Learner& learner() const { return learner_; }
  const esn::Compensator& compensator() const { return compensator_; }
  const control::Controller& base() const { return *base_; }
  const LearningControllerParams& params() const { return params_; }

 private:
  esn::StateSample sample_of(const dynamics::RigidBodyState& state) const;
  control::DisturbanceCompensation clipped(const esn::CompensatorOutput& estimate);
  void learn(const esn::StateSample& sample);
  void update_fallback(bool weights_held);

  LearningControllerParams params_;
  esn::SnapshotLimits limits_;
  std::unique_ptr<control::Controller> base_;
  esn::Learner learner_;
  esn::Compensator compensator_;
  control::DisturbanceCompensation external_;
  /// Wrench held since the last update (reported or, failing that, the base output).
  esn::AppliedWrench applied_;
  Eigen::Vector3d measured_acceleration_ned_mps2_ = Eigen::Vector3d::Zero();
  std::uint64_t next_step_ = 0;
  bool learner_alive_ = true;
  LearningStatus status_;
};

}  // namespace tf::sim
