#include "tf/sim/residual_model_controller.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "envelope_clip.hpp"

#include "tf/esn/compensator.hpp"
#include "tf/fnn/predictor.hpp"
#include "tf/fnn/quadrotor_signature.hpp"
#include "tf/params/checks.hpp"
#include "tf/sim/learning_controller.hpp"

namespace tf::sim {

ResidualModelControllerParams ResidualModelControllerParams::for_vehicle(const dynamics::VehicleParams& vehicle) {
  // One definition of the envelope for both learning controllers.
  const auto esn = LearningControllerParams::for_vehicle(vehicle, 0.01);
  ResidualModelControllerParams p;
  p.force_envelope_N = esn.force_envelope_N;
  p.torque_envelope_Nm = esn.torque_envelope_Nm;
  return p;
}

void ResidualModelControllerParams::validate() const {
  for (int i = 0; i < 3; ++i) {
    params::require_non_negative("limits.force_envelope_N[" + std::to_string(i) + "]", force_envelope_N[i]);
    params::require_non_negative("limits.torque_envelope_Nm[" + std::to_string(i) + "]", torque_envelope_Nm[i]);
  }
}

namespace {

const fnn::FnnModel& signed_model(const fnn::FnnModel& model, const std::string& source) {
  fnn::require_signature(model, fnn::quadrotor_input_names(), fnn::quadrotor_output_names(), source);
  return model;
}

// fnn: a static map of this step's input (5.12b).
class FnnEstimator final : public detail::ResidualEstimator {
 public:
  FnnEstimator(const fnn::FnnModel& model, const std::string& source)
      : predictor_(signed_model(model, source)), input_(esn::kQuadrotorInputCount) {}
  bool estimate(const esn::StateSample& sample, Eigen::Ref<Eigen::VectorXd> output) override {
    esn::encode_input(sample, input_);
    predictor_.predict(input_, output);
    return output.allFinite();
  }
  void reset() override {}

 private:
  fnn::Predictor predictor_;
  Eigen::VectorXd input_;
};

const esn::FrozenReadout& checked_readout(const esn::FrozenReadout& model, const std::string& source) {
  try {
    model.validate();
  } catch (const std::invalid_argument& e) {
    throw esn::FrozenReadoutError(source + ": " + e.what());
  }
  return model;
}

// esn-offline: the reservoir runs with the flight, the readout is the stored one.
class FrozenReadoutEstimator final : public detail::ResidualEstimator {
 public:
  FrozenReadoutEstimator(const esn::FrozenReadout& model, const std::string& source)
      : compensator_(checked_readout(model, source).reservoir) {
    // validate() rebuilt the same configuration; the Compensator's reservoir is it.
    compensator_.load_weights({model.weights.data(), static_cast<std::size_t>(model.weights.size())}, 1,
                              model.trained_through_step);
  }
  bool estimate(const esn::StateSample& sample, Eigen::Ref<Eigen::VectorXd> output) override {
    const esn::CompensatorOutput& y = compensator_.step(sample);
    output.head<3>() = y.force_ned_N;
    output.tail<3>() = y.torque_body_Nm;
    return y.valid && output.allFinite();
  }
  void reset() override { compensator_.reset_reservoir(); }

 private:
  esn::Compensator compensator_;
};

}  // namespace

ResidualModelController::ResidualModelController(std::unique_ptr<control::Controller> base,
                                                 std::unique_ptr<detail::ResidualEstimator> model,
                                                 const ResidualModelControllerParams& params)
    : base_(std::move(base)), model_(std::move(model)), params_(params), output_(esn::kQuadrotorOutputCount) {
  if (!base_) throw std::invalid_argument("ResidualModelController: base controller is null");
  params_.validate();
}

ResidualModelController::ResidualModelController(std::unique_ptr<control::Controller> base,
                                                 const fnn::FnnModel& model,
                                                 const ResidualModelControllerParams& params,
                                                 const std::string& source)
    : ResidualModelController(std::move(base), std::make_unique<FnnEstimator>(model, source), params) {}

ResidualModelController::ResidualModelController(std::unique_ptr<control::Controller> base,
                                                 const esn::FrozenReadout& model,
                                                 const ResidualModelControllerParams& params,
                                                 const std::string& source)
    : ResidualModelController(std::move(base), std::make_unique<FrozenReadoutEstimator>(model, source), params) {}

ResidualModelController::~ResidualModelController() = default;

dynamics::ThrustTorque ResidualModelController::update(const dynamics::RigidBodyState& state,
                                                       const control::ReferencePoint& reference, double dt_s) {
  // No step: the model's input (5.12b) does not use it.
  const esn::StateSample sample = esn_state_sample(0, state);
  status_ = ResidualModelStatus{};
  control::DisturbanceCompensation c;
  // (5.12b): the same input encoding the ESN and the training labels use.
  if (esn::all_finite(sample)) status_.valid = model_->estimate(sample, output_);
  if (status_.valid) {
    status_.estimate.force_ned_N = output_.head<3>();
    status_.estimate.torque_body_Nm = output_.tail<3>();
    c = status_.estimate;
    status_.force_clipped = detail::clip_box(c.force_ned_N, params_.force_envelope_N);
    status_.torque_clipped = detail::clip_box(c.torque_body_Nm, params_.torque_envelope_Nm);
  }
  status_.compensation = c;
  c.force_ned_N += external_.force_ned_N;
  c.torque_body_Nm += external_.torque_body_Nm;
  base_->set_compensation(c);
  return base_->update(state, reference, dt_s);
}

void ResidualModelController::reset() {
  base_->reset();
  model_->reset();
  status_ = ResidualModelStatus{};
}

}  // namespace tf::sim
