#include "tf/sim/residual_model_controller.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "envelope_clip.hpp"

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

}  // namespace

ResidualModelController::ResidualModelController(std::unique_ptr<control::Controller> base,
                                                 const fnn::FnnModel& model,
                                                 const ResidualModelControllerParams& params,
                                                 const std::string& source)
    : base_(std::move(base)),
      predictor_(signed_model(model, source)),
      params_(params),
      input_(esn::kQuadrotorInputCount),
      output_(esn::kQuadrotorOutputCount) {
  if (!base_) throw std::invalid_argument("ResidualModelController: base controller is null");
  params_.validate();
}

dynamics::ThrustTorque ResidualModelController::update(const dynamics::RigidBodyState& state,
                                                       const control::ReferencePoint& reference, double dt_s) {
  // No step: the model's input (5.12b) does not use it.
  const esn::StateSample sample = esn_state_sample(0, state);
  status_ = ResidualModelStatus{};
  control::DisturbanceCompensation c;
  if (esn::all_finite(sample)) {
    // (5.12b): the same input encoding the ESN and the training labels use.
    esn::encode_input(sample, input_);
    predictor_.predict(input_, output_);
    status_.valid = output_.allFinite();
  }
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
  status_ = ResidualModelStatus{};
}

}  // namespace tf::sim
