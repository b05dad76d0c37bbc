#include "tf/deploy/vehicle_scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <limits>

#include "tf/config/yaml_node.hpp"
#include "tf/scenario/scenario_loader.hpp"

namespace tf::deploy {

std::string vehicle_scenario_yaml(const std::string& base_scenario_path, const VehicleScenario& vehicle) {
  const config::Node base = config::Node::load_file(base_scenario_path);
  YAML::Node root = YAML::Clone(base.yaml());
  // The text is written elsewhere: every path in it relative to the base file becomes absolute.
  const std::filesystem::path base_dir = std::filesystem::absolute(base_scenario_path).parent_path();
  if (root["vehicle"]) {
    root["vehicle"] = std::filesystem::absolute(
                          scenario::resolve_vehicle_path(base_scenario_path, root["vehicle"].as<std::string>()))
                          .lexically_normal()
                          .string();
  }
  for (const char* law : {"fnn", "esn_offline"}) {  // their `model:` files (fnn_loader.cpp)
    YAML::Node controllers = root["controllers"];
    if (!controllers || !controllers.IsMap() || !controllers[law] || !controllers[law].IsMap()) continue;
    YAML::Node model = controllers[law]["model"];
    if (!model || !model.IsScalar()) continue;
    const std::filesystem::path path = model.as<std::string>();
    if (path.is_relative()) controllers[law]["model"] = (base_dir / path).lexically_normal().string();
  }
  root["vehicle_id"] = vehicle.vehicle_id;
  if (vehicle.offset_ned_m) {
    std::array<double, 3> offset = *vehicle.offset_ned_m;
    if (base.has("offset_ned_m")) {
      const auto own = base.numbers("offset_ned_m", 3);
      for (int i = 0; i < 3; ++i) offset[i] += own[i];
    }
    YAML::Node seq(YAML::NodeType::Sequence);
    seq.SetStyle(YAML::EmitterStyle::Flow);
    for (double v : offset) seq.push_back(v);
    root["offset_ned_m"] = seq;
  }
  YAML::Emitter out;
  out.SetDoublePrecision(std::numeric_limits<double>::max_digits10);
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace tf::deploy
