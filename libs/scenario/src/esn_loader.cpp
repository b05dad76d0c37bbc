// controllers.esn -> sim::LearningControllerParams (keys in tf/scenario/esn_loader.hpp).
#include "tf/scenario/esn_loader.hpp"

#include <limits>

#include "tf/config/fields.hpp"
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
  node.expect_keys(config::field_keys<esn::ReservoirConfig>(esn::kReservoirFields, {"input_offset", "input_scale"}));
  config::read_fields<esn::ReservoirConfig>(node, esn::kReservoirFields, r);
  const auto n = static_cast<std::size_t>(esn::kQuadrotorInputCount);
  if (node.has("input_offset")) r.input_offset = vector_of(node, "input_offset", n);
  if (node.has("input_scale")) r.input_scale = vector_of(node, "input_scale", n);
  validated_at(node, [&] { r.validate(); });
}

void load_readout(const config::Node& node, esn::ReadoutConfig& r) {
  node.expect_keys(config::field_keys<esn::ReadoutConfig>(esn::kReadoutFields, {"form"}));
  config::read_fields<esn::ReadoutConfig>(node, esn::kReadoutFields, r);
  const std::string form = node.choice_or("form", "auto", {"auto", "primal", "dual"});
  r.form = form == "primal" ? esn::RidgeFormChoice::kPrimal
           : form == "dual" ? esn::RidgeFormChoice::kDual
                            : esn::RidgeFormChoice::kAuto;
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
