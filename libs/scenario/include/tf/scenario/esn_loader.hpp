#pragma once
// controllers.esn: the online-learning part of the `esn` and `adaptive+esn` controllers
// (thesis 5.10-5.12, Algorithm 2). Absent keys keep Table 5.1 (reservoir, readout) and
// LearningControllerParams::for_vehicle (nominal model, envelopes).
//
//   esn:
//     reservoir: {units_per_layer, layer_count, input_scaling, inter_layer_scaling,
//                 spectral_radius, leak_rate, washout_steps,
//                 input_offset: [10], input_scale: [10]}   # u = [p_z, v(3), eta(3), w(3)]
//     readout:   {window_samples, min_train_samples, ridge_lambda, forgetting_factor,
//                 form: auto | primal | dual, primal_refresh_period, condition_iterations}
//     limits:    {max_weight_norm, max_staleness_steps, readopt_after_snapshots,
//                 force_envelope_N: x | [x, y, z], torque_envelope_Nm: x | [x, y, z]}
//     label_source: velocity_difference | specific_force   # (5.5) by default; label_maker.hpp
//
// The reservoir seed is not configurable: each run draws it from its run seed
// (sim::learner_seed), so `--seeds N` flies N different reservoirs.
#include <optional>

#include "tf/config/yaml_node.hpp"
#include "tf/dynamics/vehicle_params.hpp"
#include "tf/sim/learning_controller.hpp"

namespace tf::scenario {

/// control_period_s is the labels' T_s (5.5). Errors throw config::ConfigError at the
/// offending key.
sim::LearningControllerParams load_esn(const std::optional<config::Node>& node,
                                       const dynamics::VehicleParams& vehicle, double control_period_s);

}  // namespace tf::scenario
