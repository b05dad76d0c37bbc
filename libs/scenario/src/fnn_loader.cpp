// controllers.fnn -> FnnSettings (keys in tf/scenario/fnn_loader.hpp).
#include "tf/scenario/fnn_loader.hpp"

#include <filesystem>

#include "tf/scenario/loaders.hpp"

namespace tf::scenario {
namespace {

Eigen::Vector3d envelope(const config::Node& node, std::string_view key, const Eigen::Vector3d& fallback) {
  if (!node.has(key)) return fallback;
  if (node.child(key).is_sequence()) {
    const auto v = node.numbers(key, 3);
    return {v[0], v[1], v[2]};
  }
  return Eigen::Vector3d::Constant(node.number(key, 0, 1e12));
}

}  // namespace

FnnSettings load_fnn(const std::optional<config::Node>& node, const sim::ResidualModelControllerParams& defaults) {
  FnnSettings s;
  s.params = defaults;
  if (!node) return s;
  node->expect_keys({"model", "limits"});
  if (node->has("model")) {
    const std::filesystem::path model = node->get<std::string>("model");
    s.model_path = model.is_absolute() ? model.string()
                                       : (std::filesystem::path(node->file()).parent_path() / model).string();
  }
  if (const auto limits = node->optional_child("limits")) {
    limits->expect_keys({"force_envelope_N", "torque_envelope_Nm"});
    s.params.force_envelope_N = envelope(*limits, "force_envelope_N", s.params.force_envelope_N);
    s.params.torque_envelope_Nm = envelope(*limits, "torque_envelope_Nm", s.params.torque_envelope_Nm);
    validated_at(*limits, [&] { s.params.validate(); });
  }
  return s;
}

}  // namespace tf::scenario
