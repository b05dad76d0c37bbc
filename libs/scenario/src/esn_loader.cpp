// controllers.esn -> sim::LearningControllerParams (keys in tf/scenario/esn_loader.hpp).
#include "tf/scenario/esn_loader.hpp"

#include <limits>

#include "tf/scenario/loaders.hpp"

namespace tf::scenario {
namespace {

constexpr double kHuge = 1e12;

Eigen::VectorXd vector_of(const config::Node& node, std::string_view key, std::size_t n) {
  const auto v = node.numbers(key, n);
  Eigen::VectorXd out(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) out[static_cast<Eigen::Index>(i)] = v[i];
  return out;
}

// A scalar (the same limit on every axis) or three per-axis values.
Eigen::Vector3d envelope(const config::Node& node, std::string_view key, const Eigen::Vector3d& fallback) {
  if (!node.has(key)) return fallback;
  if (node.child(key).is_sequence()) return vector_of(node, key, 3);
  return Eigen::Vector3d::Constant(node.number(key, 0, kHuge));
}

void load_reservoir(const config::Node& node, esn::ReservoirConfig& r) {
  node.expect_keys({"units_per_layer", "layer_count", "input_scaling", "inter_layer_scaling", "spectral_radius",
                    "leak_rate", "washout_steps", "input_offset", "input_scale"});
  r.units_per_layer = node.get_or<int>("units_per_layer", r.units_per_layer);
  r.layer_count = node.get_or<int>("layer_count", r.layer_count);
  r.input_scaling = node.number_or("input_scaling", r.input_scaling, 0, kHuge);
  r.inter_layer_scaling = node.number_or("inter_layer_scaling", r.inter_layer_scaling, 0, kHuge);
  r.spectral_radius = node.number_or("spectral_radius", r.spectral_radius, 0, 100);
  r.leak_rate = node.number_or("leak_rate", r.leak_rate, 0, 1);
  r.washout_steps = node.get_or<int>("washout_steps", r.washout_steps);
  const auto n = static_cast<std::size_t>(esn::kQuadrotorInputCount);
  if (node.has("input_offset")) r.input_offset = vector_of(node, "input_offset", n);
  if (node.has("input_scale")) r.input_scale = vector_of(node, "input_scale", n);
  validated_at(node, [&] { r.validate(); });
}

void load_readout(const config::Node& node, esn::ReadoutConfig& r) {
  node.expect_keys({"window_samples", "min_train_samples", "ridge_lambda", "forgetting_factor", "form",
                    "primal_refresh_period", "condition_iterations"});
  r.window_samples = node.get_or<int>("window_samples", r.window_samples);
  r.min_train_samples = node.get_or<int>("min_train_samples", r.min_train_samples);
  r.ridge_lambda = node.number_or("ridge_lambda", r.ridge_lambda, 0, kHuge);
  r.forgetting_factor = node.number_or("forgetting_factor", r.forgetting_factor, 0, 1);
  const std::string form = node.choice_or("form", "auto", {"auto", "primal", "dual"});
  r.form = form == "primal" ? esn::RidgeFormChoice::kPrimal
           : form == "dual" ? esn::RidgeFormChoice::kDual
                            : esn::RidgeFormChoice::kAuto;
  r.primal_refresh_period = node.get_or<int>("primal_refresh_period", r.primal_refresh_period);
  r.condition_iterations = node.get_or<int>("condition_iterations", r.condition_iterations);
  validated_at(node, [&] { r.validate(); });
}

void load_limits(const config::Node& node, sim::LearningControllerParams& p) {
  node.expect_keys({"max_weight_norm", "max_staleness_steps", "force_envelope_N", "torque_envelope_Nm",
                    "readopt_after_snapshots"});
  p.max_weight_norm = node.number_or("max_weight_norm", p.max_weight_norm, 0, std::numeric_limits<double>::max());
  p.max_staleness_steps = node.get_or<std::uint64_t>("max_staleness_steps", p.max_staleness_steps);
  p.force_envelope_N = envelope(node, "force_envelope_N", p.force_envelope_N);
  p.torque_envelope_Nm = envelope(node, "torque_envelope_Nm", p.torque_envelope_Nm);
  p.readopt_after_snapshots = node.get_or<std::uint64_t>("readopt_after_snapshots", p.readopt_after_snapshots);
}

}  // namespace

sim::LearningControllerParams load_esn(const std::optional<config::Node>& node,
                                       const dynamics::VehicleParams& vehicle, double control_period_s) {
  auto p = sim::LearningControllerParams::for_vehicle(vehicle, control_period_s);
  if (!node) return p;
  node->expect_keys({"reservoir", "readout", "limits", "label_source"});
  if (const auto n = node->optional_child("label_source")) {
    const auto name = n->as<std::string>();
    if (name == "velocity_difference") {
      p.model.label_source = esn::NominalModel::LabelSource::kVelocityDifference;
    } else if (name == "specific_force") {
      p.model.label_source = esn::NominalModel::LabelSource::kSpecificForce;
    } else {
      n->fail("expected velocity_difference (thesis 5.5) or specific_force, got '" + name + "'");
    }
  }
  if (const auto r = node->optional_child("reservoir")) load_reservoir(*r, p.reservoir);
  if (const auto r = node->optional_child("readout")) load_readout(*r, p.readout);
  if (const auto l = node->optional_child("limits")) {
    load_limits(*l, p);
    validated_at(*l, [&] { p.validate(); });
  }
  validated_at(*node, [&] { p.validate(); });
  return p;
}

}  // namespace tf::scenario
