#include "tf/dataset/dataset_spec.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "tf/config/yaml_node.hpp"
#include "tf/scenario/scenario_loader.hpp"

namespace tf::dataset {

namespace {

Eigen::Vector3d vec3(const config::Node& n, std::string_view key) {
  const auto v = n.numbers(key, 3);
  return {v[0], v[1], v[2]};
}

PilotTrajectoryParams load_generator(const config::Node& g) {
  g.expect_keys({"seed", "duration_s", "box_min_ned_m", "box_max_ned_m", "max_speed_mps", "max_acceleration_mps2",
                 "min_leg_m", "max_leg_m", "min_speed_fraction", "max_yaw_step_rad", "waypoints_per_chunk",
                 "pause_max_s", "box_margin_m", "min_altitude_m"});
  PilotTrajectoryParams p;
  p.seed = g.get<std::uint64_t>("seed");
  p.duration_s = g.number("duration_s", 1.0, 1e5);
  p.box_min_ned_m = vec3(g, "box_min_ned_m");
  p.box_max_ned_m = vec3(g, "box_max_ned_m");
  p.max_speed_mps = g.number("max_speed_mps", 0.1, 50.0);
  p.max_acceleration_mps2 = g.number("max_acceleration_mps2", 0.1, 50.0);
  p.min_leg_m = g.number_or("min_leg_m", p.min_leg_m, 0.01, 1e4);
  p.max_leg_m = g.number_or("max_leg_m", p.max_leg_m, 0.01, 1e4);
  p.min_speed_fraction = g.number_or("min_speed_fraction", p.min_speed_fraction, 0.01, 1.0);
  p.max_yaw_step_rad = g.number_or("max_yaw_step_rad", p.max_yaw_step_rad, 0.0, 6.3);
  p.waypoints_per_chunk = static_cast<std::uint32_t>(g.number_or("waypoints_per_chunk", p.waypoints_per_chunk, 2, 64));
  p.pause_max_s = g.number_or("pause_max_s", p.pause_max_s, 0.0, 60.0);
  p.box_margin_m = g.number_or("box_margin_m", p.box_margin_m, 0.0, 1e4);
  p.min_altitude_m = g.number_or("min_altitude_m", p.min_altitude_m, 0.0, 1e4);
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    g.fail(e.what());
  }
  return p;
}

}  // namespace

DatasetSpec load_dataset_spec(const std::string& path) {
  const auto root = config::Node::load_file(path);
  root.expect_keys({"name", "description", "scenario", "controller", "generator", "sample_period_s", "settle_s",
                    "altitude_feature"});
  DatasetSpec spec;
  spec.source_file = path;
  spec.name = root.get<std::string>("name");
  const auto scenario = root.child("scenario");
  spec.scenario_path = (std::filesystem::path(path).parent_path() / scenario.as<std::string>()).lexically_normal().string();
  if (!std::filesystem::exists(spec.scenario_path))
    scenario.fail("no scenario file at '" + spec.scenario_path + "'");
  spec.controller = root.choice_or("controller", "nominal", {"nominal", "adaptive", "logmap"});
  spec.generator = load_generator(root.child("generator"));
  spec.features.sample_period_s = root.number_or("sample_period_s", 0.05, 1e-4, 10.0);
  spec.features.settle_s = root.number_or("settle_s", 2.0, 0.0, 1e4);
  spec.features.altitude_feature = root.get_or<bool>("altitude_feature", false);
  return spec;
}

GeneratedDataset generate_dataset(const DatasetSpec& spec) {
  GeneratedDataset out;
  out.scenario = scenario::load_scenario(spec.scenario_path);
  spec.features.validate(out.scenario.control_period_s);
  auto trajectory = std::make_shared<const PilotTrajectory>(spec.generator);
  out.peak_reference_speed_mps = trajectory->peak_speed_mps();
  out.scenario.trajectory = trajectory;
  // The generator appends whole chunks; the flight ends at the requested duration.
  out.scenario.duration_s = std::min(trajectory->duration_s(), spec.generator.duration_s);
  // Start hovering at the first waypoint: the thesis's logs begin in flight too.
  out.scenario.initial_state = dynamics::RigidBodyState{};
  out.scenario.initial_state.position_ned_m = trajectory->start().position_ned_m;
  out.run = sim::run_embedded(out.scenario, spec.controller, out.scenario.seed);
  if (!out.run.metrics.finite)
    throw std::runtime_error(spec.source_file + ": the vehicle diverged while flying the generated trajectory");
  for (const auto& r : out.run.rows)
    out.peak_flown_speed_mps = std::max(out.peak_flown_speed_mps, r.truth.velocity_ned_mps.norm());
  out.table = build_feature_table(out.run.rows, out.scenario.vehicle, out.scenario.control_period_s, spec.features);
  return out;
}

}  // namespace tf::dataset
