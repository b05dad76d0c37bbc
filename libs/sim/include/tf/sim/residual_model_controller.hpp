#pragma once
// Learning-based control with an offline-trained residual model (the baselines of
// thesis 5.6.4): the same compensation (5.10)-(5.12) as the ESN controller
// (LearningController), with the disturbance estimate coming from a fixed model instead
// of an online-trained readout. Two model classes:
//
//   fnn:          y[k] = net(u[k]),  u[k] = encode_input(x[k])            (5.12b)
//   esn-offline:  y[k] = W_out features(u[0..k]): the ESN's reservoir driven by the
//                 state stream from a zero state, the readout fitted once offline and
//                 frozen (esn::FrozenReadout); reset() zeroes the reservoir
//
// then, for both:
//   clip to the envelope (per NED / body axis, as LearningController), then
//   base.set_compensation(y) and base.update(x[k], ref[k])                    (5.10-5.11)
//
// update() allocates nothing after construction.
#include <memory>

#include <Eigen/Core>

#include "tf/control/controller.hpp"
#include "tf/dynamics/vehicle_params.hpp"
#include "tf/esn/frozen_readout.hpp"
#include "tf/esn/quadrotor_io.hpp"
#include "tf/fnn/model_file.hpp"

namespace tf::sim {

namespace detail {
/// The model behind a ResidualModelController: one estimate per control step.
class ResidualEstimator {
 public:
  virtual ~ResidualEstimator() = default;
  /// [f_a_hat; tau_a_hat] for this (finite) sample into `output` (size 6); false if the
  /// model produced a non-finite value. Allocation-free.
  virtual bool estimate(const esn::StateSample& sample, Eigen::Ref<Eigen::VectorXd> output) = 0;
  /// Back to the state before the first estimate (a stateful model's memory).
  virtual void reset() = 0;
};
}  // namespace detail

struct ResidualModelControllerParams {
  /// |f_a_hat_i| <= force_envelope_N[i] per NED axis, N; |tau_a_hat_i| <= ... per body axis.
  Eigen::Vector3d force_envelope_N = Eigen::Vector3d::Constant(10.0);
  Eigen::Vector3d torque_envelope_Nm = Eigen::Vector3d::Constant(5.0);

  /// The ESN controller's envelopes for this vehicle (LearningControllerParams::for_vehicle).
  static ResidualModelControllerParams for_vehicle(const dynamics::VehicleParams& vehicle);
  /// Throws std::invalid_argument naming the field (limits.*: finite, >= 0).
  void validate() const;
};

struct ResidualModelStatus {
  /// The model's raw estimate of this step, and what was handed to the base law (clipped).
  control::DisturbanceCompensation estimate;
  control::DisturbanceCompensation compensation;
  bool force_clipped = false;
  bool torque_clipped = false;
  /// False when the state was not finite (the estimate is then zero).
  bool valid = false;
};

class ResidualModelController final : public control::Controller {
 public:
  /// Refuses (fnn::ModelFileError) a model whose inputs/outputs are not the quadrotor
  /// signature (fnn::quadrotor_input_names / quadrotor_output_names); `source` names the
  /// model in that message. Validates params.
  ResidualModelController(std::unique_ptr<control::Controller> base, const fnn::FnnModel& model,
                          const ResidualModelControllerParams& params, const std::string& source);
  /// The frozen-readout ESN (`esn-offline`). Refuses (esn::FrozenReadoutError, naming
  /// `source`) a model that does not validate (sizes, finiteness, reservoir fingerprint).
  ResidualModelController(std::unique_ptr<control::Controller> base, const esn::FrozenReadout& model,
                          const ResidualModelControllerParams& params, const std::string& source);
  ~ResidualModelController() override;

  dynamics::ThrustTorque update(const dynamics::RigidBodyState& state, const control::ReferencePoint& reference,
                                double dt_s) override;
  const control::ControllerStatus& status() const override { return base_->status(); }
  /// An extra feed-forward added to the (clipped) model estimate.
  void set_compensation(const control::DisturbanceCompensation& compensation) override { external_ = compensation; }
  void reset() override;

  const ResidualModelStatus& residual_status() const { return status_; }
  const control::Controller& base() const { return *base_; }

 private:
  ResidualModelController(std::unique_ptr<control::Controller> base, std::unique_ptr<detail::ResidualEstimator> model,
                          const ResidualModelControllerParams& params);

  std::unique_ptr<control::Controller> base_;
  std::unique_ptr<detail::ResidualEstimator> model_;
  ResidualModelControllerParams params_;
  control::DisturbanceCompensation external_;
  Eigen::VectorXd output_;
  ResidualModelStatus status_;
};

}  // namespace tf::sim
