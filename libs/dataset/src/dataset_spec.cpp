#include "tf/dataset/dataset_spec.hpp"

#include <algorithm>
#include <cmath>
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
  g.expect_keys({"type", "seed", "duration_s", "box_min_ned_m", "box_max_ned_m", "max_speed_mps", "max_acceleration_mps2",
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

StickPilotParams load_stick(const config::Node& g) {
  g.expect_keys({"type", "seed", "duration_s", "box_min_ned_m", "box_max_ned_m", "min_altitude_m", "max_speed_mps",
                 "max_climb_mps", "max_descent_mps", "max_acceleration_mps2", "max_vertical_acceleration_mps2",
                 "max_jerk_mps3", "velocity_gain_per_s", "max_yaw_rate_radps", "max_yaw_acceleration_radps2",
                 "hold_min_s", "hold_max_s", "release_probability", "min_speed_fraction", "yaw_probability"});
  StickPilotParams p;
  p.seed = g.get<std::uint64_t>("seed");
  p.duration_s = g.number("duration_s", 1.0, 1e5);
  p.box_min_ned_m = vec3(g, "box_min_ned_m");
  p.box_max_ned_m = vec3(g, "box_max_ned_m");
  p.min_altitude_m = g.number_or("min_altitude_m", p.min_altitude_m, 0.0, 1e4);
  p.max_speed_mps = g.number("max_speed_mps", 0.1, 50.0);
  p.max_climb_mps = g.number_or("max_climb_mps", p.max_climb_mps, 0.01, 20.0);
  p.max_descent_mps = g.number_or("max_descent_mps", p.max_descent_mps, 0.01, 20.0);
  p.max_acceleration_mps2 = g.number("max_acceleration_mps2", 0.1, 50.0);
  p.max_vertical_acceleration_mps2 =
      g.number_or("max_vertical_acceleration_mps2", p.max_vertical_acceleration_mps2, 0.1, 50.0);
  p.max_jerk_mps3 = g.number_or("max_jerk_mps3", p.max_jerk_mps3, 0.1, 1000.0);
  p.velocity_gain_per_s = g.number_or("velocity_gain_per_s", p.velocity_gain_per_s, 0.01, 50.0);
  p.max_yaw_rate_radps = g.number_or("max_yaw_rate_radps", p.max_yaw_rate_radps, 0.0, 10.0);
  p.max_yaw_acceleration_radps2 = g.number_or("max_yaw_acceleration_radps2", p.max_yaw_acceleration_radps2, 0.01, 100.0);
  p.hold_min_s = g.number_or("hold_min_s", p.hold_min_s, 0.01, 60.0);
  p.hold_max_s = g.number_or("hold_max_s", p.hold_max_s, 0.01, 600.0);
  p.release_probability = g.number_or("release_probability", p.release_probability, 0.0, 1.0);
  p.min_speed_fraction = g.number_or("min_speed_fraction", p.min_speed_fraction, 0.0, 1.0);
  p.yaw_probability = g.number_or("yaw_probability", p.yaw_probability, 0.0, 1.0);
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
                    "altitude_feature", "rotor_speed_feature", "feature_source"});
  DatasetSpec spec;
  spec.source_file = path;
  spec.name = root.get<std::string>("name");
  const auto scenario = root.child("scenario");
  spec.scenario_path = (std::filesystem::path(path).parent_path() / scenario.as<std::string>()).lexically_normal().string();
  if (!std::filesystem::exists(spec.scenario_path))
    scenario.fail("no scenario file at '" + spec.scenario_path + "'");
  spec.controller = root.choice_or("controller", "nominal", {"nominal", "adaptive", "logmap"});
  const auto generator = root.child("generator");
  spec.generator_type = generator.choice_or("type", "waypoints", {"waypoints", "stick"}) == "stick"
                            ? DatasetSpec::Generator::kStick
                            : DatasetSpec::Generator::kWaypoints;
  if (spec.generator_type == DatasetSpec::Generator::kStick)
    spec.stick = load_stick(generator);
  else
    spec.generator = load_generator(generator);
  spec.features.sample_period_s = root.number_or("sample_period_s", 0.05, 1e-4, 10.0);
  spec.features.settle_s = root.number_or("settle_s", 2.0, 0.0, 1e4);
  spec.features.altitude_feature = root.get_or<bool>("altitude_feature", false);
  spec.features.rotor_speed_feature = root.get_or<bool>("rotor_speed_feature", false);
  spec.features.source = root.choice_or("feature_source", "truth", {"truth", "measured"}) == "measured"
                             ? FeatureOptions::Source::kMeasured
                             : FeatureOptions::Source::kTruth;
  return spec;
}

double DatasetSpec::duration_s() const {
  return generator_type == Generator::kStick ? stick.duration_s : generator.duration_s;
}

void DatasetSpec::scale_duration(double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor))
    throw std::invalid_argument("DatasetSpec::scale_duration: factor must be finite and > 0");
  stick.duration_s *= factor;
  generator.duration_s *= factor;
}

GeneratedDataset generate_dataset(const DatasetSpec& spec) {
  GeneratedDataset out;
  out.scenario = scenario::load_scenario(spec.scenario_path);
  spec.features.validate(out.scenario.control_period_s);
  out.scenario.initial_state = dynamics::RigidBodyState{};
  // Start hovering at the generator's first point: the thesis's logs begin in flight too.
  if (spec.generator_type == DatasetSpec::Generator::kStick) {
    auto trajectory = std::make_shared<const StickTrajectory>(spec.stick);
    out.peak_reference_speed_mps = trajectory->peak_speed_mps();
    out.scenario.trajectory = trajectory;
    out.scenario.duration_s = std::min(trajectory->duration_s(), spec.stick.duration_s);
    out.scenario.initial_state.position_ned_m = trajectory->start().position_ned_m;
  } else {
    auto trajectory = std::make_shared<const PilotTrajectory>(spec.generator);
    out.peak_reference_speed_mps = trajectory->peak_speed_mps();
    out.scenario.trajectory = trajectory;
    // The generator appends whole chunks; the flight ends at the requested duration.
    out.scenario.duration_s = std::min(trajectory->duration_s(), spec.generator.duration_s);
    out.scenario.initial_state.position_ned_m = trajectory->start().position_ned_m;
  }
  out.run = sim::run_embedded(out.scenario, spec.controller, out.scenario.seed);
  if (!out.run.metrics.finite)
    throw std::runtime_error(spec.source_file + ": the vehicle diverged while flying the generated trajectory");
  for (const auto& r : out.run.rows)
    out.peak_flown_speed_mps = std::max(out.peak_flown_speed_mps, r.truth.velocity_ned_mps.norm());
  out.table = build_feature_table(out.run.rows, out.scenario.vehicle, out.scenario.control_period_s, spec.features);
  return out;
}

}  // namespace tf::dataset
