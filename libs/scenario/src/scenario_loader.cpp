#include "tf/scenario/scenario_loader.hpp"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "tf/config/fields.hpp"
#include "tf/scenario/disturbance_loader.hpp"
#include "tf/scenario/sensor_suite_loader.hpp"
#include "tf/trajectory/shifted.hpp"

namespace tf::scenario {

std::string resolve_vehicle_path(const std::string& scenario_path, const std::string& vehicle) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(scenario_path).parent_path();
  if (vehicle.find('/') != std::string::npos || vehicle.ends_with(".yaml")) return (dir / vehicle).lexically_normal();
  return (dir / ".." / "vehicles" / (vehicle + ".yaml")).lexically_normal();
}

sim::ScenarioSpec load_scenario(const std::string& path, const std::optional<std::string>& vehicle_file) {
  const config::Node root = config::Node::load_file(path);
  // The numbers are declared with their structs (kScenarioFields, kPlantFields); the
  // rest are sections with loaders of their own.
  std::vector<std::string> keys = config::field_keys<sim::ScenarioSpec>(
      sim::kScenarioFields,
      {"name", "description", "vehicle", "initial_state", "sensors", "mass_schedule", "disturbances", "ground_effect",
       "trajectory", "controllers", "lockstep", "published_results", "report_spans", "reference_envelope", "ground",
       "initial_rotor_speed_radps", "sensor_suite", "state_source", "estimator", "offset_ned_m"});
  config::add_field_keys<dynamics::PlantOptions>(keys, dynamics::kPlantFields);
  root.expect_keys(keys);
  sim::ScenarioSpec spec;
  spec.source_file = path;
  spec.name = root.get<std::string>("name");
  config::read_fields<sim::ScenarioSpec>(root, sim::kScenarioFields, spec);
  config::read_fields<dynamics::PlantOptions>(root, dynamics::kPlantFields, spec.plant);

  spec.vehicle_name = root.get<std::string>("vehicle");
  const std::string vehicle_path = vehicle_file.value_or(resolve_vehicle_path(path, spec.vehicle_name));
  try {
    const config::Node vehicle = config::Node::load_file(vehicle_path);
    spec.vehicle = load_vehicle(vehicle);
    const VehicleLimits limits = load_vehicle_limits(vehicle);
    spec.reference_envelope = limits.reference_envelope;
    spec.plant.ground_contact = limits.ground_contact;
  } catch (const config::ConfigError& e) {
    root.child("vehicle").fail(std::string("cannot load the vehicle: ") + e.what());
  }
  if (const auto n = root.optional_child("reference_envelope")) load_reference_envelope(*n, spec.reference_envelope);
  spec.plant.ground_contact.plane = root.choice_or("ground", "plane", {"plane", "none"}) == "plane";
  if (root.has("initial_rotor_speed_radps")) {
    const auto w = root.numbers("initial_rotor_speed_radps", 4);
    spec.plant.initial_rotor_speed_radps = dynamics::RotorSpeeds{w[0], w[1], w[2], w[3]};
  }

  if (const auto n = root.optional_child("initial_state")) spec.initial_state = load_initial_state(*n);
  if (const auto n = root.optional_child("sensors")) spec.sensors = load_sensors(*n, spec.control_period_s);
  if (const auto n = root.optional_child("sensor_suite")) spec.sensor_suite = load_sensor_suite(*n);
  if (const auto n = root.optional_child("state_source")) {
    spec.state_source = load_state_source(*n);
    if (spec.state_source == sim::StateSource::kEstimated) {
      if (!spec.sensor_suite) n->fail("state_source estimated needs a sensor_suite (imu, position, barometer, yaw)");
      const double ratio = spec.control_period_s * spec.sensor_suite->imu.sample_rate_hz;
      if (ratio < 0.5 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
        n->fail("control_period_s must be a whole number of IMU periods (imu.sample_rate_hz " +
                std::to_string(spec.sensor_suite->imu.sample_rate_hz) + ")");
      }
    }
  }
  if (const auto n = root.optional_child("estimator")) spec.estimator_initial = load_estimator_initial(*n);
  if (const auto n = root.optional_child("mass_schedule")) spec.plant.mass_schedule = load_mass_schedule(*n);
  validated_at(root, [&] { spec.plant.validate(); });

  if (const auto n = root.optional_child("disturbances")) spec.disturbances = load_disturbances(*n);
  if (const auto n = root.optional_child("ground_effect")) {
    auto ge = load_ground_effect(*n, spec.vehicle.rotor.prop_radius_m, 2.0 * spec.vehicle.moment_arm_m);
    bool uses_ground = ge.params.model != disturbance::GroundEffectModel::kNone;
    for (const auto& sw : ge.switches) uses_ground = uses_ground || sw.model != disturbance::GroundEffectModel::kNone;
    if (uses_ground && !spec.plant.ground_contact.plane)
      n->fail("a ground-effect model needs the ground plane: this scenario has 'ground: none'");
    spec.ground_effect = ge.params;
    spec.ground_effect_switches = ge.switches;
  }
  spec.trajectory = load_trajectory(root.child("trajectory"));
  if (root.has("offset_ned_m")) {
    // The whole flight moved (a fleet's vehicle in its own place): start and reference.
    const auto o = root.numbers("offset_ned_m", 3);
    const Eigen::Vector3d offset_ned_m(o[0], o[1], o[2]);
    if (offset_ned_m.cwiseAbs().maxCoeff() > 1e5) root.child("offset_ned_m").fail("expected each component within 1e5 m");
    spec.initial_state.position_ned_m += offset_ned_m;
    spec.trajectory = std::make_shared<trajectory::ShiftedTrajectory>(spec.trajectory, offset_ned_m);
    spec.offset_ned_m = {o[0], o[1], o[2]};
  }
  spec.controllers = load_controllers(root.optional_child("controllers"), spec.vehicle, spec.control_period_s);
  if (const auto n = root.optional_child("published_results")) {
    for (const auto& e : n->elements()) {
      e.expect_keys({"controller", "mae_m", "source"});
      sim::PublishedResult r;
      r.controller = e.get<std::string>("controller");
      const auto mae = e.numbers("mae_m", 3);
      r.mae_m = {mae[0], mae[1], mae[2]};
      r.source = e.get_or<std::string>("source", "");
      spec.published_results.push_back(r);
    }
  }
  if (const auto n = root.optional_child("report_spans")) {
    for (const auto& e : n->elements()) {
      e.expect_keys({"from_s", "to_s", "label"});
      sim::ReportSpan span;
      span.from_s = e.number("from_s", 0, 1e6);
      span.to_s = e.number("to_s", 0, 1e6);
      if (!(span.to_s > span.from_s)) e.child("to_s").fail("expected to_s > from_s");
      span.label = e.get_or<std::string>("label", "");
      spec.report_spans.push_back(span);
    }
  }
  if (const auto n = root.optional_child("lockstep")) {
    n->expect_keys(config::field_keys<sim::ScenarioSpec>(sim::kLockstepFields));
    config::read_fields<sim::ScenarioSpec>(*n, sim::kLockstepFields, spec);
  }
  config::validate_at(root, spec);
  return spec;
}

}  // namespace tf::scenario
