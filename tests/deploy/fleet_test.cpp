// Fleet manifests (tf/deploy/fleet.hpp, fleet_expansion.hpp): `vehicles:` as a count or a
// list, and the expansion into per-vehicle service sets plus one logger.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tf/deploy/fleet_expansion.hpp"
#include "tf/deploy/manifest_loader.hpp"
#include "tf/deploy/vehicle_scenario.hpp"
#include "tf/deploy/start_order.hpp"
#include "tf/scenario/scenario_loader.hpp"

namespace {

using tf::deploy::Manifest;
using tf::deploy::ServiceSpec;

std::string source(const std::string& rel) { return std::string(std::getenv("TRUSTFLY_SOURCE_DIR")) + "/" + rel; }

Manifest load(const std::string& text) {
  tf::deploy::LoadOptions o;
  o.cpu_count = 2;
  return tf::deploy::load_manifest_text(text, "fleet.yaml", source("deploy"), o);
}

std::string error_of(const std::string& text) {
  try {
    load(text);
  } catch (const tf::config::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << text;
  return "";
}

const std::string kSet =
    "domain: 7\n"
    "scenario: ../configs/scenarios/thesis-5.6.3.yaml\n"
    "seed: 3\n"
    "services:\n"
    "  controller: {executable: trustfly-controller, args: [--controller, esn, --learner, sync], cpu: [0]}\n"
    "  disturbance: {executable: trustfly-disturbance, cpu: [0]}\n"
    "  plant: {executable: trustfly-plant, cpu: [0], after: [disturbance, logger]}\n"
    "  learner: {executable: trustfly-learner, cpu: [1]}\n"
    "  logger: {executable: trustfly-logger, cpu: [1], after: [learner]}\n";

const ServiceSpec& named(const Manifest& m, const std::string& name) {
  const ServiceSpec* s = m.find(name);
  if (s == nullptr) throw std::runtime_error("no service " + name);
  return *s;
}

std::string arg_after(const std::vector<std::string>& args, const std::string& option) {
  const auto it = std::find(args.begin(), args.end(), option);
  return it == args.end() || it + 1 == args.end() ? "" : *(it + 1);
}

}  // namespace

TEST(FleetManifest, CountGivesIdsOneToNSpacedEast) {
  const Manifest m = load(kSet + "vehicles: 3\nnear_miss_radius_m: 2\n");
  ASSERT_TRUE(m.fleet);
  ASSERT_EQ(m.fleet->vehicles.size(), 3u);
  EXPECT_EQ(m.fleet->near_miss_radius_m, 2.0);
  for (std::uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(m.fleet->vehicles[i].vehicle_id, i + 1);
    EXPECT_EQ(m.fleet->vehicles[i].offset_ned_m, (std::array<double, 3>{0, 5.0 * i, 0}));
  }
  const Manifest spaced = load(kSet + "vehicles: 2\nvehicle_spacing_ned_m: [3, 0, 0]\n");
  EXPECT_EQ(spaced.fleet->vehicles[1].offset_ned_m, (std::array<double, 3>{3, 0, 0}));
  EXPECT_FALSE(load(kSet).fleet);
}

TEST(FleetManifest, ListWithPerVehicleOverrides) {
  const Manifest m = load(kSet +
                          "vehicles:\n"
                          "  - id: 4\n"
                          "  - id: 9\n"
                          "    seed: 11\n"
                          "    offset_ned_m: [0, 6, 0]\n"
                          "    controller: nominal\n"
                          "    cpu: {controller: [1], learner: 0}\n");
  ASSERT_EQ(m.fleet->vehicles.size(), 2u);
  const auto& v = m.fleet->vehicles[1];
  EXPECT_EQ(v.vehicle_id, 9u);
  EXPECT_EQ(v.seed, 11u);
  EXPECT_EQ(v.offset_ned_m, (std::array<double, 3>{0, 6, 0}));
  EXPECT_EQ(v.controller, "nominal");
  EXPECT_EQ(v.cpus.at("controller"), std::vector<int>{1});
  EXPECT_EQ(v.cpus.at("learner"), std::vector<int>{0});
}

TEST(FleetManifest, BadFleetsNameTheKey) {
  EXPECT_NE(error_of(kSet + "vehicles: 0\n").find("vehicles"), std::string::npos);
  EXPECT_NE(error_of(kSet + "vehicles: 65\n").find("[1, 64]"), std::string::npos);
  EXPECT_NE(error_of(kSet + "vehicles: [{id: 1}, {id: 1}]\n").find("vehicle id 1 is already used"), std::string::npos);
  EXPECT_NE(error_of(kSet + "vehicles: [{id: 1, colour: red}]\n").find("colour"), std::string::npos);
  EXPECT_NE(error_of(kSet + "vehicles: [{seed: 1}]\n").find("id"), std::string::npos);
  EXPECT_NE(error_of(kSet + "vehicles: [{id: 1, cpu: {pilot: 0}}]\n").find("no service 'pilot'"), std::string::npos);
  EXPECT_NE(error_of(kSet + "vehicles: [{id: 1, cpu: {logger: 0}}]\n").find("serves every vehicle"), std::string::npos);
  EXPECT_NE(error_of(kSet + "vehicles: [{id: 1, cpu: {plant: 5}}]\n").find("CPU 5 does not exist"), std::string::npos);
  EXPECT_NE(error_of(kSet + "vehicles: [{id: 1, offset_ned_m: [1, 2]}]\n").find("offset_ned_m"), std::string::npos);
  EXPECT_NE(error_of(kSet + "vehicles: [{id: 1}]\nvehicle_spacing_ned_m: [1, 0, 0]\n").find("only with 'vehicles: N'"),
            std::string::npos);
  EXPECT_NE(error_of(kSet + "near_miss_radius_m: 1\n").find("only with 'vehicles:'"), std::string::npos);
  EXPECT_NE(error_of(kSet + "vehicles: 2\nnear_miss_radius_m: -1\n").find("near_miss_radius_m"), std::string::npos);
  // A mistyped law is refused with the manifest, not when that vehicle's controller starts.
  const std::string law = error_of(kSet + "vehicles: [{id: 1, controller: esnn}]\n");
  EXPECT_NE(law.find("vehicles[0].controller"), std::string::npos) << law;
  EXPECT_NE(law.find("expected one of none, nominal, adaptive, logmap, esn, adaptive+esn, fnn, esn-offline, got 'esnn'"),
            std::string::npos)
      << law;
}

TEST(FleetExpansion, PerVehicleSetsAndOneLogger) {
  const Manifest m = load(kSet +
                          "vehicles:\n"
                          "  - id: 1\n"
                          "  - id: 2\n"
                          "    seed: 11\n"
                          "    offset_ned_m: [0, 6, 0]\n"
                          "    controller: nominal\n"
                          "    cpu: {controller: [1]}\n");
  const auto fleet = tf::deploy::expand_fleet(m, "/run/dir");
  const Manifest& x = fleet.manifest;
  ASSERT_EQ(x.services.size(), 9u);  // 4 per vehicle + the logger
  std::vector<std::string> names;
  for (const auto& s : x.services) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"controller-v1", "disturbance-v1", "plant-v1", "learner-v1", "controller-v2",
                                             "disturbance-v2", "plant-v2", "learner-v2", "logger"}));
  EXPECT_EQ(x.plant_indexes(), (std::vector<std::size_t>{2, 6}));

  const ServiceSpec& plant2 = named(x, "plant-v2");
  EXPECT_EQ(plant2.after, (std::vector<std::string>{"disturbance-v2", "logger"}));
  EXPECT_EQ(plant2.identity, "plant");
  EXPECT_EQ(plant2.vehicle_id, 2u);
  const auto plant_args = tf::deploy::service_arguments(x, plant2);
  EXPECT_EQ(arg_after(plant_args, "--scenario"), "/run/dir/vehicle-2.yaml");
  EXPECT_EQ(arg_after(plant_args, "--seed"), "11");
  EXPECT_EQ(arg_after(plant_args, "--wait-for-recorders"), "logger");
  EXPECT_EQ(arg_after(tf::deploy::service_arguments(x, named(x, "plant-v1")), "--seed"), "3");  // the manifest's

  EXPECT_EQ(arg_after(named(x, "controller-v2").args, "--controller"), "nominal");
  EXPECT_EQ(arg_after(named(x, "controller-v1").args, "--controller"), "esn");
  EXPECT_EQ(named(x, "controller-v2").cpus, std::vector<int>{1});
  EXPECT_EQ(named(x, "controller-v1").cpus, std::vector<int>{0});

  const ServiceSpec& logger = named(x, "logger");
  EXPECT_FALSE(logger.vehicle_id);
  EXPECT_EQ(logger.after, (std::vector<std::string>{"learner-v1", "learner-v2"}));
  EXPECT_EQ(arg_after(logger.args, "--stop-count"), "2");
  EXPECT_EQ(arg_after(tf::deploy::service_arguments(x, logger), "--scenario"), m.scenario_path);
  EXPECT_NO_THROW(tf::deploy::start_order(x));  // every renamed `after` exists

  ASSERT_EQ(fleet.scenarios.size(), 2u);
  EXPECT_EQ(fleet.scenarios[1].path, "/run/dir/vehicle-2.yaml");
  EXPECT_NE(fleet.scenarios[1].text.find("vehicle_id: 2"), std::string::npos) << fleet.scenarios[1].text;
}

TEST(FleetExpansion, VehicleScenarioMovesTheWholeFlight) {
  const std::string base = source("configs/scenarios/thesis-5.6.3.yaml");
  const auto own = tf::scenario::load_scenario(base);
  const std::string dir = ::testing::TempDir();
  const std::string path = dir + "/fleet-test-vehicle.yaml";
  {
    // Given relative to the working directory, as a user types it: the vehicle file is found from elsewhere.
    const std::string relative_base = std::filesystem::relative(base).string();
    std::ofstream(path) << tf::deploy::vehicle_scenario_yaml(relative_base, {7, std::array<double, 3>{1, 6, 0}});
  }
  const auto moved = tf::scenario::load_scenario(path);
  std::remove(path.c_str());
  EXPECT_EQ(moved.vehicle_id, 7u);
  EXPECT_EQ(moved.vehicle.mass_kg, own.vehicle.mass_kg);  // the vehicle file is found from elsewhere
  EXPECT_EQ(moved.initial_state.position_ned_m, own.initial_state.position_ned_m + Eigen::Vector3d(1, 6, 0));
  for (double t : {0.0, 3.3, 17.0}) {
    EXPECT_EQ(moved.trajectory->sample(t).position_ned_m, own.trajectory->sample(t).position_ned_m + Eigen::Vector3d(1, 6, 0));
    EXPECT_EQ(moved.trajectory->sample(t).velocity_ned_mps, own.trajectory->sample(t).velocity_ned_mps);
  }
  EXPECT_EQ(moved.step_count(), own.step_count());
}

TEST(FleetExpansion, SharedLearnerIsOneServiceServingEveryVehicle) {
  const Manifest m = load(kSet +
                          "learners: shared\n"
                          "vehicles:\n"
                          "  - id: 1\n"
                          "  - id: 2\n"
                          "    seed: 11\n"
                          "  - id: 5\n");
  ASSERT_EQ(m.fleet->learners, tf::deploy::LearnerPlacement::kShared);
  const auto fleet = tf::deploy::expand_fleet(m, "/run/dir");
  const Manifest& x = fleet.manifest;
  std::vector<std::string> names;
  for (const auto& s : x.services) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"controller-v1", "disturbance-v1", "plant-v1", "controller-v2",
                                             "disturbance-v2", "plant-v2", "controller-v5", "disturbance-v5",
                                             "plant-v5", "learner", "logger"}));
  const ServiceSpec& learner = named(x, "learner");
  EXPECT_FALSE(learner.vehicle_id);
  EXPECT_EQ(learner.cpus, std::vector<int>{1});
  const auto args = tf::deploy::service_arguments(x, learner);
  EXPECT_EQ(arg_after(args, "--scenario"), "/run/dir/vehicle-{id}.yaml");
  EXPECT_EQ(arg_after(args, "--vehicles"), "1,2,5");
  EXPECT_EQ(arg_after(args, "--seed"), "3");  // the manifest's; vehicle 2 its own:
  EXPECT_EQ(arg_after(args, "--vehicle-seed"), "2=11");
  EXPECT_EQ(std::count(args.begin(), args.end(), "--vehicle-seed"), 1);
  // The logger's `after: [learner]` is the one learner; the per-vehicle services are untouched.
  EXPECT_EQ(named(x, "logger").after, std::vector<std::string>{"learner"});
  EXPECT_EQ(named(x, "plant-v2").after, (std::vector<std::string>{"disturbance-v2", "logger"}));
  EXPECT_NO_THROW(tf::deploy::start_order(x));

  // per_vehicle (the default) is the learner-v<id> set.
  EXPECT_EQ(load(kSet + "vehicles: 2\n").fleet->learners, tf::deploy::LearnerPlacement::kPerVehicle);
  const Manifest per = load(kSet + "vehicles: 2\nlearners: per_vehicle\n");
  EXPECT_NE(tf::deploy::expand_fleet(per, "/run/dir").manifest.find("learner-v2"), nullptr);
}

TEST(FleetManifest, BadLearnersNameTheKey) {
  EXPECT_NE(error_of(kSet + "vehicles: 2\nlearners: pooled\n").find("learners"), std::string::npos);
  EXPECT_NE(error_of(kSet + "vehicles: 2\nlearners: pooled\n").find("shared"), std::string::npos);
  EXPECT_NE(error_of(kSet + "learners: shared\n").find("only with 'vehicles:'"), std::string::npos);
  EXPECT_NE(error_of(kSet + "learners: shared\nvehicles: [{id: 1, cpu: {learner: 0}}]\n")
                .find("one process serving every vehicle (learners: shared)"),
            std::string::npos);
}
