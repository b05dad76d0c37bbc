// controllers: the gains of every law the scenario may be flown with. All laws use the
// vehicle file's nominal mass and inertia as their model (the truth may change through
// mass_schedule; the controllers are not told).
#include <memory>
#include <string>
#include <vector>

#include "tf/config/fields.hpp"
#include "tf/control/adaptive_geometric_controller.hpp"
#include "tf/control/nominal_geometric_controller.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/esn/frozen_readout.hpp"
#include "tf/fnn/model_file.hpp"
#include "tf/scenario/esn_loader.hpp"
#include "tf/scenario/fnn_loader.hpp"
#include "tf/scenario/scenario_loader.hpp"

namespace tf::scenario {
namespace {

// Both laws get 90 % of the rotors' maximum collective: the allocator serves thrust first,
// so a law allowed to ask for 100 % leaves no torque when its position loop saturates
// (seen after the 4.6.2 flip and in the 4.6.4 figure-8).
constexpr double kMaxThrustFraction = 0.9;
double thrust_cap_N(const dynamics::VehicleParams& v) {
  return kMaxThrustFraction * 4.0 * v.rotor.thrust_coefficient_N_per_radps2 * v.rotor.max_speed_radps *
         v.rotor.max_speed_radps;
}

Eigen::Matrix3d diag3(const config::Node& node, std::string_view key) {
  const auto v = node.numbers(key, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]).asDiagonal();
}

control::NominalGeometricParams load_nominal(const std::optional<config::Node>& node,
                                             const dynamics::VehicleParams& vehicle) {
  using control::NominalGeometricParams;
  control::NominalGainDesign design;
  bool preset = false;
  if (node) {
    std::vector<std::string> keys = config::field_keys<NominalGeometricParams>(
        control::kNominalFields, {"preset", "Kp_N_per_m", "Kv_N_per_mps", "Kr_Nm_per_rad", "Kw_Nms_per_rad"});
    config::add_field_keys<control::NominalGainDesign>(keys, control::kNominalGainDesignFields);
    node->expect_keys(keys);
    if (node->has("preset")) node->choice("preset", {"thesis_ch5"});
    config::read_fields<control::NominalGainDesign>(*node, control::kNominalGainDesignFields, design);
    config::validate_at(*node, design);
    // Bandwidths given with a preset design the gains anew.
    preset = node->has("preset") && !node->has("position_bandwidth_radps") && !node->has("attitude_bandwidth_radps");
  }
  NominalGeometricParams p = preset ? NominalGeometricParams::thesis_ch5()
                                    : NominalGeometricParams::for_vehicle(vehicle.mass_kg, vehicle.inertia_kgm2,
                                                                          design.position_bandwidth_radps,
                                                                          design.attitude_bandwidth_radps);
  if (node) {
    if (node->has("Kp_N_per_m")) p.Kp_N_per_m = diag3(*node, "Kp_N_per_m");
    if (node->has("Kv_N_per_mps")) p.Kv_N_per_mps = diag3(*node, "Kv_N_per_mps");
    if (node->has("Kr_Nm_per_rad")) p.Kr_Nm_per_rad = diag3(*node, "Kr_Nm_per_rad");
    if (node->has("Kw_Nms_per_rad")) p.Kw_Nms_per_rad = diag3(*node, "Kw_Nms_per_rad");
    config::read_fields<NominalGeometricParams>(*node, control::kNominalFields, p);
    // Present: feed the compensation's rate forward into w_ref, filtered with this
    // time constant (NominalGeometricParams::feed_forward_compensation_rate).
    p.feed_forward_compensation_rate = node->has("compensation_rate_filter_s");
  }
  // The model is the vehicle's nominal one, whatever preset the gains came from.
  p.gravity_mps2 = vehicle.gravity_mps2;
  p.mass_kg = vehicle.mass_kg;
  p.inertia_kgm2 = vehicle.inertia_kgm2;
  p.max_thrust_N = thrust_cap_N(vehicle);
  if (node) config::validate_at(*node, p);
  return p;
}

control::AdaptiveGeometricParams load_adaptive(const std::optional<config::Node>& node,
                                               const dynamics::VehicleParams& vehicle, double control_period_s) {
  using control::AdaptiveGeometricParams;
  double mass_min = 0.5 * vehicle.mass_kg, mass_max = 2.0 * vehicle.mass_kg;
  control::AdaptiveGainDesign design;
  design.inertia_max_diag_kgm2 = 2.0 * vehicle.inertia_kgm2.diagonal();
  // Defaults scale with the control rate (a 50 Hz loop cannot hold a 20 rad/s attitude
  // bandwidth within the rotors' torque): see AdaptiveGeometricParams::recommended_*.
  design.attitude_bandwidth_radps = AdaptiveGeometricParams::recommended_attitude_bandwidth_radps(control_period_s);
  const bool preset = node && node->has("preset");
  if (node) {
    std::vector<std::string> keys =
        config::field_keys<AdaptiveGeometricParams>(control::kAdaptiveFields, {"preset", "mass_bounds_kg"});
    config::add_field_keys<control::AdaptiveGainDesign>(keys, control::kAdaptiveGainDesignFields);
    node->expect_keys(keys);
    if (node->has("mass_bounds_kg")) {
      const auto b = node->numbers("mass_bounds_kg", 2);
      if (!(b[0] > 0 && b[0] < b[1])) node->child("mass_bounds_kg").fail("expected 0 < min < max");
      mass_min = b[0];
      mass_max = b[1];
    }
    config::read_fields<control::AdaptiveGainDesign>(*node, control::kAdaptiveGainDesignFields, design);
    if (!node->has("position_gain_per_s"))
      design.position_gain_per_s =
          AdaptiveGeometricParams::recommended_position_gain_per_s(design.attitude_bandwidth_radps);
    config::validate_at(*node, design);
    if (preset) node->choice("preset", {"thesis_parrot_mini"});
  } else {
    design.position_gain_per_s =
        AdaptiveGeometricParams::recommended_position_gain_per_s(design.attitude_bandwidth_radps);
  }
  AdaptiveGeometricParams p;
  if (preset) {
    p = AdaptiveGeometricParams::thesis_parrot_mini();
  } else {
    const config::Node where = node ? *node : config::Node::load_string("{}", "(defaults)");
    p = validated_at(where, [&] {
      return AdaptiveGeometricParams::for_vehicle(vehicle.mass_kg, vehicle.inertia_kgm2, mass_min, mass_max,
                                                  design.inertia_max_diag_kgm2, design.attitude_bandwidth_radps,
                                                  design.position_gain_per_s, design.yaw_bandwidth_radps);
    });
  }
  // Deviations from (4.17) (libs/control/README.md) are off unless the file turns them on.
  if (node) config::read_fields<AdaptiveGeometricParams>(*node, control::kAdaptiveFields, p);
  p.gravity_mps2 = vehicle.gravity_mps2;
  if (!preset) p.max_thrust_N = thrust_cap_N(vehicle);
  if (node) config::validate_at(*node, p);
  return p;
}

}  // namespace

sim::ControllerSettings load_controllers(const std::optional<config::Node>& node,
                                         const dynamics::VehicleParams& vehicle, double control_period_s) {
  sim::ControllerSettings settings;
  std::optional<config::Node> nominal_node, adaptive_node, esn_node, fnn_node, esn_offline_node;
  settings.open_loop_rotor_speed_radps = dynamics::hover_rotor_speeds(vehicle, vehicle.mass_kg);
  if (node) {
    node->expect_keys({"default", "nominal", "adaptive", "esn", "fnn", "esn_offline", "none"});
    settings.default_controller = node->choice_or("default", "nominal", sim::kControllerNames);
    nominal_node = node->optional_child("nominal");
    adaptive_node = node->optional_child("adaptive");
    esn_node = node->optional_child("esn");
    fnn_node = node->optional_child("fnn");
    esn_offline_node = node->optional_child("esn_offline");
    if (const auto none = node->optional_child("none")) {
      none->expect_keys({"rotor_speed_radps"});
      const auto w = none->numbers("rotor_speed_radps", 4);
      for (std::size_t i = 0; i < 4; ++i) settings.open_loop_rotor_speed_radps[i] = w[i];
    }
  }
  const auto nominal = load_nominal(nominal_node, vehicle);
  const auto adaptive = load_adaptive(adaptive_node, vehicle, control_period_s);
  // Construct each law once here so that a bad gain set (e.g. (4.19)) fails at load time.
  const config::Node where = adaptive_node ? *adaptive_node : node ? *node : config::Node::load_string("{}", "(defaults)");
  validated_at(where, [&] { control::AdaptiveGeometricController check(adaptive); });
  const auto esn = load_esn(esn_node, vehicle, control_period_s);
  settings.learning = esn;
  // The fnn compensation is clipped like the esn one unless its own limits say otherwise.
  sim::ResidualModelControllerParams fnn_defaults;
  fnn_defaults.force_envelope_N = esn.force_envelope_N;
  fnn_defaults.torque_envelope_Nm = esn.torque_envelope_Nm;
  const FnnSettings fnn = load_fnn(fnn_node, fnn_defaults);
  settings.residual_model_path = fnn.model_path;
  // Same keys (model, limits) for the frozen-readout ESN; same default envelope.
  const FnnSettings esn_offline = load_fnn(esn_offline_node, fnn_defaults);
  settings.offline_readout_path = esn_offline.model_path;
  settings.make = [nominal, adaptive](const std::string& name) -> std::unique_ptr<control::Controller> {
    if (name == "nominal") return std::make_unique<control::NominalGeometricController>(nominal);
    if (name == "adaptive") return std::make_unique<control::AdaptiveGeometricController>(adaptive);
    if (name == "logmap") return std::make_unique<control::AdaptiveGeometricController>(adaptive.without_adaptation());
    if (name == "esn" || name == "adaptive+esn" || name == "fnn" || name == "esn-offline")
      throw std::invalid_argument("controller '" + name + "' needs the run context: use make_for_run");
    std::string names;
    for (const auto n : sim::kControllerNames) names += (names.empty() ? "" : ", ") + std::string(n);
    throw std::invalid_argument("unknown controller '" + name + "'; expected one of: " + names);
  };
  // (5.10)-(5.12) around the nominal law (`esn`, the thesis) or the adaptive one; the
  // run seed draws the reservoir, the run's period is the labels' T_s.
  settings.make_for_run = [make = settings.make, nominal, adaptive, esn_settings = settings, fnn_params = fnn.params,
                            esn_offline_params = esn_offline.params](
                              const std::string& name,
                              const sim::ControllerContext& context) -> std::unique_ptr<control::Controller> {
    if (name == "fnn") {
      // (5.10)-(5.12) around the nominal law with the offline model of 5.6.4.
      if (context.residual_model_path.empty()) {
        throw std::invalid_argument("controller 'fnn' needs a model file: controllers.fnn.model or --model FILE");
      }
      return std::make_unique<sim::ResidualModelController>(
          std::make_unique<control::NominalGeometricController>(nominal),
          fnn::read_model_file(context.residual_model_path), fnn_params, context.residual_model_path);
    }
    if (name == "esn-offline") {
      // (5.10)-(5.12) around the nominal law with the ESN's reservoir and a readout
      // fitted once offline (trustfly model train --kind esn-offline).
      if (context.offline_readout_path.empty()) {
        throw std::invalid_argument(
            "controller 'esn-offline' needs a readout file: controllers.esn_offline.model or --readout-model FILE");
      }
      return std::make_unique<sim::ResidualModelController>(
          std::make_unique<control::NominalGeometricController>(nominal),
          esn::read_frozen_readout_file(context.offline_readout_path), esn_offline_params,
          context.offline_readout_path);
    }
    if (name != "esn" && name != "adaptive+esn") return make(name);
    const sim::LearningControllerParams p = sim::learning_params_for_run(esn_settings, context);
    std::unique_ptr<control::Controller> base;
    if (name == "esn") {
      base = std::make_unique<control::NominalGeometricController>(nominal);
    } else {
      base = std::make_unique<control::AdaptiveGeometricController>(adaptive);
    }
    return std::make_unique<sim::LearningController>(std::move(base), p);
  };
  return settings;
}

}  // namespace tf::scenario
