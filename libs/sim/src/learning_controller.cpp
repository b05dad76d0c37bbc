#include "tf/sim/learning_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "envelope_clip.hpp"

namespace tf::sim {

namespace {

[[noreturn]] void fail(const std::string& field, const std::string& expected, double got) {
  std::ostringstream s;
  s << field << ": expected " << expected << ", got " << got;
  throw std::invalid_argument(s.str());
}

void require_envelope(const std::string& field, const Eigen::Vector3d& envelope) {
  for (int i = 0; i < 3; ++i) {
    // 0 is allowed: it switches that axis of the compensation off.
    if (!(envelope[i] >= 0.0) || !std::isfinite(envelope[i])) {
      fail(field + "[" + std::to_string(i) + "]", "a finite value >= 0", envelope[i]);
    }
  }
}

}  // namespace

void LearningControllerParams::validate() const {
  esn::LearnerConfig{reservoir, readout, model}.validate();
  if (!(max_weight_norm > 0.0) || std::isnan(max_weight_norm)) {
    fail("limits.max_weight_norm", "a value in (0, +inf]", max_weight_norm);
  }
  if (max_staleness_steps < 1) {
    fail("limits.max_staleness_steps", ">= 1 (synchronous mode delivers weights of age 1)",
         static_cast<double>(max_staleness_steps));
  }
  require_envelope("limits.force_envelope_N", force_envelope_N);
  require_envelope("limits.torque_envelope_Nm", torque_envelope_Nm);
  if (readopt_after_snapshots < 1) {
    fail("limits.readopt_after_snapshots", ">= 1", static_cast<double>(readopt_after_snapshots));
  }
}

const char* to_string(FallbackReason reason) {
  switch (reason) {
    case FallbackReason::kNone: return "none";
    case FallbackReason::kStale: return "weights stale";
    case FallbackReason::kLearnerLost: return "learner lost";
  }
  return "unknown";
}

LearningControllerParams LearningControllerParams::for_vehicle(const dynamics::VehicleParams& vehicle,
                                                               double control_period_s) {
  LearningControllerParams p;
  p.model.mass_kg = vehicle.mass_kg;
  p.model.inertia_kgm2 = vehicle.inertia_kgm2;
  p.model.gravity_mps2 = vehicle.gravity_mps2;
  p.model.sample_time_s = control_period_s;
  const double weight_N = vehicle.mass_kg * vehicle.gravity_mps2;
  p.force_envelope_N = Eigen::Vector3d::Constant(0.5 * weight_N);
  p.torque_envelope_Nm = Eigen::Vector3d::Constant(vehicle.moment_arm_m * weight_N);
  return p;
}

namespace {
const LearningControllerParams& checked(const LearningControllerParams& params) {
  params.validate();
  return params;
}
}  // namespace

LearningController::LearningController(std::unique_ptr<control::Controller> base,
                                       const LearningControllerParams& params)
    : params_(checked(params)),
      base_(std::move(base)),
      learner_(esn::LearnerConfig{params.reservoir, params.readout, params.model}),
      compensator_(params.reservoir) {
  if (!base_) throw std::invalid_argument("LearningController: base controller is null");
  limits_.max_weight_frobenius_norm = params_.max_weight_norm;
  limits_.max_age_steps = params_.max_staleness_steps;
  // Ages are counted in control steps; a seconds limit needs a clock (the DDS services).
  limits_.max_age_s = std::numeric_limits<double>::infinity();
  limits_.validate();
}

esn::StateSample esn_state_sample(std::uint64_t step, const dynamics::RigidBodyState& state) {
  esn::StateSample s;
  s.step = step;
  s.position_ned_m = state.position_ned_m;
  s.velocity_ned_mps = state.velocity_ned_mps;
  s.R_ned_from_body = state.R_ned_from_body;
  s.angular_velocity_body_radps = state.angular_velocity_body_radps;
  return s;
}

esn::StateSample esn_state_sample(std::uint64_t step, const dynamics::RigidBodyState& state,
                                  const Eigen::Vector3d& measured_acceleration_ned_mps2) {
  esn::StateSample s = esn_state_sample(step, state);
  s.acceleration_ned_mps2 = measured_acceleration_ned_mps2;
  return s;
}

esn::StateSample LearningController::sample_of(const dynamics::RigidBodyState& state) const {
  return esn_state_sample(next_step_, state, measured_acceleration_ned_mps2_);
}

esn::SnapshotVerdict LearningController::offer_snapshot(const esn::SnapshotView& snapshot) {
  // Age at the step where the weights would first be used (the next update). A
  // snapshot trained "in the future" belongs to another run: stale.
  esn::SnapshotAge age;
  age.steps = snapshot.trained_through_step < next_step_ ? next_step_ - snapshot.trained_through_step
                                                          : std::numeric_limits<std::uint64_t>::max();
  age.seconds = static_cast<double>(age.steps) * params_.model.sample_time_s;
  if (snapshot.trained_through_step >= next_step_) age.seconds = std::numeric_limits<double>::infinity();
  const esn::SnapshotVerdict verdict = compensator_.offer(snapshot, limits_, age);
  if (verdict.accepted()) {
    ++status_.snapshots_applied;
    if (status_.fallback) ++status_.fresh_snapshots_in_fallback;
  } else {
    count_refused_snapshot(verdict.decision);
  }
  status_.applied_version = compensator_.applied_version();
  status_.applied_trained_through_step = compensator_.applied_trained_through_step();
  return verdict;
}

void LearningController::count_refused_snapshot(esn::SnapshotDecision reason) {
  ++status_.snapshots_rejected;
  ++status_.rejected_by_reason[static_cast<std::size_t>(reason)];
  status_.fresh_snapshots_in_fallback = 0;  // the re-adoption needs them in a row
  status_.last_reject = reason;
  status_.last_reject_step = next_step_;
}

control::DisturbanceCompensation LearningController::clipped(const esn::CompensatorOutput& estimate) {
  control::DisturbanceCompensation c;
  status_.estimate.force_ned_N = estimate.force_ned_N;
  status_.estimate.torque_body_Nm = estimate.torque_body_Nm;
  c.force_ned_N = estimate.force_ned_N;
  c.torque_body_Nm = estimate.torque_body_Nm;
  status_.force_clipped = detail::clip_box(c.force_ned_N, params_.force_envelope_N);
  status_.torque_clipped = detail::clip_box(c.torque_body_Nm, params_.torque_envelope_Nm);
  return c;
}

void LearningController::learn(const esn::StateSample& sample) {
  // 1. Algorithm 2 on the measured stream: label k-1, window, retrain through k-1.
  const esn::LearnerStepResult& learned = learner_.step(sample, applied_);
  status_.learner_version = learner_.version();
  status_.label_valid = learned.label.valid;
  status_.label_step = learned.label.step;
  status_.label = learned.label.label;
  status_.prediction_valid = learned.prediction_valid;
  status_.prediction = learned.prediction;
  if (learned.trained) status_.train_residual_rms = learner_.last_train_report().residual_rms;

  // 2. Synchronous mode: the snapshot trained just now (through k-1) is offered for
  // use at step k.
  if (learned.trained) offer_snapshot(learner_.snapshot_view());
}

void LearningController::update_fallback(bool weights_held) {
  if (!status_.fallback) {
    // Nothing to fall back from before the first weights, unless the learner is gone.
    FallbackReason reason = FallbackReason::kNone;
    if (!learner_alive_) {
      reason = FallbackReason::kLearnerLost;
    } else if (weights_held && status_.weights_expired) {
      reason = FallbackReason::kStale;
    }
    if (reason != FallbackReason::kNone) {
      status_.fallback = true;
      status_.fallback_reason = reason;
      status_.fresh_snapshots_in_fallback = 0;
      ++status_.fallbacks;
    }
    return;
  }
  if (!learner_alive_) status_.fallback_reason = FallbackReason::kLearnerLost;
  const bool fresh = weights_held && !status_.weights_expired;
  if (learner_alive_ && fresh && status_.fresh_snapshots_in_fallback >= params_.readopt_after_snapshots) {
    status_.fallback = false;
    status_.fallback_reason = FallbackReason::kNone;
    status_.fresh_snapshots_in_fallback = 0;
  }
}

dynamics::ThrustTorque LearningController::update(const dynamics::RigidBodyState& state,
                                                  const control::ReferencePoint& reference, double dt_s) {
  const std::uint64_t k = next_step_;
  const esn::StateSample sample = sample_of(state);
  status_.step = k;
  // 1.-2. in process, unless a learner service trains and offers its snapshots.
  if (!params_.external_learner) learn(sample);

  // 3. Compensator: same reservoir, driven by the same state, newest accepted weights.
  const esn::CompensatorOutput& estimate = compensator_.step(sample);
  const bool held = compensator_.has_weights();
  status_.weights_expired = held && k - compensator_.applied_trained_through_step() > params_.max_staleness_steps;
  update_fallback(held);
  status_.compensating = estimate.valid && !status_.weights_expired && !status_.fallback;

  // 4. (5.10)-(5.11) through the base law's feed-forward.
  control::DisturbanceCompensation compensation;
  if (status_.compensating) {
    compensation = clipped(estimate);
  } else {
    status_.estimate = control::DisturbanceCompensation{};
    status_.force_clipped = status_.torque_clipped = false;
  }
  status_.compensation = compensation;
  compensation.force_ned_N += external_.force_ned_N;
  compensation.torque_body_Nm += external_.torque_body_Nm;
  base_->set_compensation(compensation);
  const dynamics::ThrustTorque command = base_->update(state, reference, dt_s);

  // Until ControllerRole reports the allocated wrench, assume the command is applied.
  applied_.thrust_N = command.thrust_N;
  applied_.torque_body_Nm = command.torque_body_Nm;
  next_step_ = k + 1;
  return command;
}

void LearningController::record_applied(const dynamics::ThrustTorque& applied) {
  applied_.thrust_N = applied.thrust_N;
  applied_.torque_body_Nm = applied.torque_body_Nm;
}

void LearningController::reset() {
  base_->reset();
  learner_.reset();
  compensator_.clear_weights();
  compensator_.reset_reservoir();
  applied_ = esn::AppliedWrench{};
  // A new step sequence: the learner sees a gap-free restart from step 0 because its
  // label maker forgot the previous sample.
  next_step_ = 0;
  learner_alive_ = true;
  const std::uint64_t applied_version = compensator_.applied_version();
  status_ = LearningStatus{};
  status_.applied_version = applied_version;
}

}  // namespace tf::sim
