#pragma once
// controllers.fnn: the offline residual-model controller (`fnn`, thesis 5.6.4's FNN
// baseline): the nominal law plus the compensation (5.10)-(5.12) with a trained model.
//
//   fnn:
//     model: PATH                 # model file (`trustfly model train`); relative to the
//                                 # scenario file; `trustfly sim --model` overrides it
//     limits: {force_envelope_N: x | [x, y, z], torque_envelope_Nm: x | [x, y, z]}
//
// Absent limits are the esn section's envelopes, so both learning controllers are
// clipped alike. controllers.esn_offline (the `esn-offline` controller: the ESN's
// reservoir with a frozen readout, `trustfly model train --kind esn-offline`) has the
// same keys; its `model` is the readout file (`trustfly sim --readout-model` overrides it).
#include <optional>
#include <string>

#include "tf/config/yaml_node.hpp"
#include "tf/sim/residual_model_controller.hpp"

namespace tf::scenario {

struct FnnSettings {
  sim::ResidualModelControllerParams params;
  std::string model_path;  ///< resolved against the scenario file; empty: not given
};

FnnSettings load_fnn(const std::optional<config::Node>& node, const sim::ResidualModelControllerParams& defaults);

}  // namespace tf::scenario
