#pragma once
// Training labels from consecutive samples through the discrete model (5.5):
//
//   (5.5a)  v[k+1] = v[k] + T_s/m (m g e3 + f_u[k] + f_a[k])
//   (5.5b)  w[k+1] = w[k] + T_s J^-1 (-w[k]^ J w[k] + tau_u[k] + tau_a[k])
//
// solved for the disturbance at the earlier sample (Algorithm 2, CalculateLabel):
//
//   f_a[k-1]   = m (v[k] - v[k-1]) / T_s - m g e3 - f_u[k-1]
//   tau_a[k-1] = J (w[k] - w[k-1]) / T_s + w[k-1]^ J w[k-1] - tau_u[k-1]
//
// with the nominal m and J. The gyroscopic term uses w[k-1], the angular velocity at
// the start of the interval, because (5.5b) is an explicit Euler step. f_u is the rotor
// force in NED, f_u[k-1] = R[k-1] [0, 0, -T[k-1]] (thrust T >= 0 along body -z,
// docs/conventions.md), with the attitude at the start of the interval for the same
// reason. Whatever the true plant does beyond this model (drag, ground effect,
// discretisation error, mass and inertia error) lands in the label: that is the residual
// the ESN learns.
//
// Specific-force labels (LabelSource::kSpecificForce), an option beside (5.5): the force
// label takes the mean acceleration over the interval from the accelerometer (bias-
// corrected by the estimator, rotated to NED, gravity added; StateSample::
// acceleration_ned_mps2 of the later sample) instead of the velocity difference:
//
//   f_a[k-1] = m a_meas[k-1, k] - m g e3 - f_u[k-1]
//
// For a noise-free state the two agree: (v[k] - v[k-1]) / T_s is exactly the mean
// acceleration over the interval. (5.5) is the velocity-difference form, what the
// thesis's simulation computes from the true state. On a real vehicle the velocity is
// an estimate whose corrections at each position fix turn into label noise of
// m dv / T_s; the accelerometer's mean over T_s is measured directly. The torque label
// stays (5.5b): there is no angular accelerometer.
#include <cstdint>

#include <Eigen/Core>

#include "tf/esn/quadrotor_io.hpp"
#include "tf/esn/types.hpp"

namespace tf::esn {

/// The nominal model P = (m, J, T_s) of Algorithm 2, plus g.
struct NominalModel {
  double mass_kg = 1.0;
  /// Body-frame (FRD) inertia about the centre of mass, kg m^2; symmetric positive definite.
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Identity();
  double gravity_mps2 = 9.81;
  /// T_s, the sample interval (thesis 5.6: 0.02 s).
  double sample_time_s = 0.02;
  /// Which force label (the file comment); (5.5) by default.
  enum class LabelSource : std::uint8_t { kVelocityDifference, kSpecificForce };
  LabelSource label_source = LabelSource::kVelocityDifference;

  /// Throws std::invalid_argument("<field>: expected <range>, got <value>").
  void validate() const;
};

/// The label for `previous.step` from `previous`, `current` (one sample later) and the
/// wrench held between them. Does not check that the steps are consecutive.
Wrench6 make_label(const NominalModel& model, const StateSample& previous, const StateSample& current,
                   const AppliedWrench& applied_from_previous);

/// Result of LabelMaker::push.
struct LabelResult {
  /// False for the first sample, after a gap or repeat in the step sequence, or when the
  /// sample, the wrench or the label is not finite.
  bool valid = false;
  /// The sample the label belongs to: current step - 1.
  std::uint64_t step = 0;
  Wrench6 label = Wrench6::Zero();
};

/// Keeps the previous sample and turns each new one into the label of the previous step.
class LabelMaker {
 public:
  /// Validates the model.
  explicit LabelMaker(const NominalModel& model);

  /// `applied_from_previous` is the wrench held from the previous sample to this one.
  LabelResult push(const StateSample& current, const AppliedWrench& applied_from_previous);
  /// Forget the previous sample.
  void reset() { has_previous_ = false; }
  const NominalModel& model() const { return model_; }

 private:
  NominalModel model_;
  StateSample previous_;
  bool has_previous_ = false;
};

}  // namespace tf::esn
