#pragma once
// Learning-based control with an offline-trained residual model (the FNN baseline of
// thesis 5.6.4): the same compensation (5.10)-(5.12) as the ESN controller
// (LearningController), with the disturbance estimate coming from a fixed model instead
// of an online-trained readout:
//
//   y[k] = [f_a_hat; tau_a_hat][k] = model(u[k]),  u[k] = encode_input(x[k])  (5.12b)
//   clip to the envelope (per NED / body axis, as LearningController), then
//   base.set_compensation(y) and base.update(x[k], ref[k])                    (5.10-5.11)
//
// update() allocates nothing after construction.
#include <memory>

#include <Eigen/Core>

#include "tf/control/controller.hpp"
#include "tf/dynamics/vehicle_params.hpp"
#include "tf/esn/quadrotor_io.hpp"
#include "tf/fnn/model_file.hpp"
#include "tf/fnn/predictor.hpp"

namespace tf::sim {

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

  dynamics::ThrustTorque update(const dynamics::RigidBodyState& state, const control::ReferencePoint& reference,
                                double dt_s) override;
  const control::ControllerStatus& status() const override { return base_->status(); }
  /// An extra feed-forward added to the (clipped) model estimate.
  void set_compensation(const control::DisturbanceCompensation& compensation) override { external_ = compensation; }
  void reset() override;

  const ResidualModelStatus& residual_status() const { return status_; }
  const control::Controller& base() const { return *base_; }

 private:
  std::unique_ptr<control::Controller> base_;
  fnn::Predictor predictor_;
  ResidualModelControllerParams params_;
  control::DisturbanceCompensation external_;
  Eigen::VectorXd input_;
  Eigen::VectorXd output_;
  ResidualModelStatus status_;
};

}  // namespace tf::sim
