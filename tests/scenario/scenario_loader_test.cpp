// Scenario files load into the values the libraries expect, and every bad input is
// reported with its file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/config_error.hpp"
#include "tf/scenario/scenario_loader.hpp"

using tf::testing::config_error_of;

namespace {

std::string source_dir() { return std::getenv("TRUSTFLY_SOURCE_DIR"); }

// Writes a scenario next to a copy of a vehicle file, in a fresh temp tree.
std::string write_scenario(const std::string& name, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("tf-scenario-test-" + std::to_string(::getpid()));
  fs::create_directories(root / "scenarios");
  fs::create_directories(root / "vehicles");
  fs::copy_file(source_dir() + "/configs/vehicles/thesis-ch5.yaml", root / "vehicles" / "thesis-ch5.yaml",
                fs::copy_options::overwrite_existing);
  const fs::path file = root / "scenarios" / name;
  std::ofstream(file) << text;
  return file.string();
}

const char* kMinimal =
    "name: t\n"
    "vehicle: thesis-ch5\n"
    "duration_s: 2\n"
    "control_period_s: 0.02\n"
    "trajectory:\n"
    "  - {type: hover, position_ned_m: [0, 0, -5]}\n";

}  // namespace

TEST(ScenarioLoader, EveryShippedScenarioLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_dir() + "/configs/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW({
      const auto spec = tf::scenario::load_scenario(entry.path().string());
      EXPECT_GT(spec.step_count(), 0u);
      EXPECT_TRUE(spec.trajectory);
    });
    ++count;
  }
  EXPECT_GT(count, 0);
}

TEST(ScenarioLoader, ThesisScenarioAHasTheThesisValues) {
  const auto spec = tf::scenario::load_scenario(source_dir() + "/configs/scenarios/thesis-5.6.3.yaml");
  EXPECT_EQ(spec.vehicle.mass_kg, 2.95);
  EXPECT_EQ(spec.vehicle.inertia_kgm2, Eigen::Matrix3d::Identity() * 0.5);
  EXPECT_EQ(spec.step_count(), 1000u);
  EXPECT_EQ(spec.seed_count, 20u);
  EXPECT_EQ(spec.initial_state.position_ned_m, Eigen::Vector3d(0, 0, -5));
  ASSERT_EQ(spec.disturbances.size(), 2u);
  const auto force = spec.disturbances[0].make()->evaluate(3.0, spec.initial_state);
  EXPECT_EQ(force.force_ned_N, Eigen::Vector3d(5, 3, 0));
  const auto torque = spec.disturbances[1].make()->evaluate(0.25, spec.initial_state);
  EXPECT_NEAR(torque.torque_body_Nm.x(), 2.0, 1e-12);
  EXPECT_NEAR(torque.torque_body_Nm.y(), -2.0, 1e-12);
  const auto ref = spec.trajectory->sample(M_PI);
  EXPECT_NEAR(ref.position_ned_m.x(), std::cos(0.5 * M_PI), 1e-12);
  EXPECT_NEAR(ref.position_ned_m.y(), std::sin(M_PI), 1e-12);
  EXPECT_NEAR(ref.position_ned_m.z(), -5.0, 1e-12);
}

TEST(ScenarioLoader, TypoInAKeyNamesFileLineAndSuggestion) {
  const auto path = write_scenario("typo.yaml", std::string(kMinimal) + "contol_period_s: 0.01\n");
  const auto e = config_error_of([&] { tf::scenario::load_scenario(path); });
  EXPECT_NE(e.find("typo.yaml:7:1"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'control_period_s'"), std::string::npos) << e;
}

TEST(ScenarioLoader, BadValuesAreErrorsAtTheirLine) {
  const auto path = write_scenario("range.yaml", std::string(kMinimal) + "physics_step_s: 0.01\n");
  const auto e = config_error_of([&] { tf::scenario::load_scenario(path); });
  EXPECT_NE(e.find("range.yaml:7"), std::string::npos) << e;
  EXPECT_NE(e.find("physics_step_s"), std::string::npos) << e;

  const auto traj = write_scenario("traj.yaml",
                                   "name: t\nvehicle: thesis-ch5\nduration_s: 2\ncontrol_period_s: 0.02\n"
                                   "trajectory:\n  - {type: hoover, position_ned_m: [0, 0, -5]}\n");
  const auto e2 = config_error_of([&] { tf::scenario::load_scenario(traj); });
  EXPECT_NE(e2.find("traj.yaml:6"), std::string::npos) << e2;
  EXPECT_NE(e2.find("got 'hoover'"), std::string::npos) << e2;
}

TEST(ScenarioLoader, MissingVehicleFileIsNamed) {
  const auto path = write_scenario("novehicle.yaml",
                                   "name: t\nvehicle: no-such-vehicle\nduration_s: 2\ncontrol_period_s: 0.02\n"
                                   "trajectory:\n  - {type: hover, position_ned_m: [0, 0, -5]}\n");
  const auto e = config_error_of([&] { tf::scenario::load_scenario(path); });
  EXPECT_NE(e.find("novehicle.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("no-such-vehicle.yaml: cannot open"), std::string::npos) << e;
}

TEST(ScenarioLoader, UnknownControllerNameIsRefused) {
  const auto spec = tf::scenario::load_scenario(write_scenario("ok.yaml", kMinimal));
  EXPECT_THROW(spec.controllers.make("pid"), std::invalid_argument);
  EXPECT_TRUE(spec.controllers.make("nominal"));
  EXPECT_TRUE(spec.controllers.make("adaptive"));
  EXPECT_TRUE(spec.controllers.make("logmap"));
}

TEST(ScenarioLoader, TheReferenceEnvelopeComesFromTheVehicleAndTheScenarioOverridesIt) {
  const auto plain = tf::scenario::load_scenario(write_scenario("envelope0.yaml", kMinimal));
  // thesis-ch5.yaml declares its own limits.
  EXPECT_EQ(plain.reference_envelope.thrust_max_N, 60.0);
  EXPECT_EQ(plain.reference_envelope.yaw_rate_max_radps, 2.0);
  EXPECT_EQ(plain.plant.ground_contact.touchdown_speed_max_mps, 2.0);
  EXPECT_EQ(plain.plant.ground_contact.ground_tilt_max_rad, 0.8);
  EXPECT_TRUE(plain.plant.ground_contact.plane);
  EXPECT_FALSE(plain.plant.initial_rotor_speed_radps);

  const auto spec = tf::scenario::load_scenario(write_scenario(
      "envelope1.yaml", std::string(kMinimal) +
                            "reference_envelope:\n"
                            "  flight_volume_min_ned_m: [-5, -5, -10]\n"
                            "  flight_volume_max_ned_m: [5, 5, 0]\n"
                            "  speed_max_mps: 2.5\n"
                            "ground: none\n"
                            "initial_rotor_speed_radps: [700, 701, 702, 703]\n"));
  EXPECT_EQ(spec.reference_envelope.flight_volume_min_ned_m, Eigen::Vector3d(-5, -5, -10));
  EXPECT_EQ(spec.reference_envelope.speed_max_mps, 2.5);
  EXPECT_EQ(spec.reference_envelope.thrust_max_N, 60.0) << "the vehicle's value where the scenario says nothing";
  EXPECT_FALSE(spec.plant.ground_contact.plane);
  ASSERT_TRUE(spec.plant.initial_rotor_speed_radps);
  EXPECT_EQ((*spec.plant.initial_rotor_speed_radps)[3], 703.0);
}

TEST(ScenarioLoader, BadEnvelopeAndGroundKeysAreNamed) {
  auto error = [](const std::string& name, const std::string& extra) {
    return config_error_of([&] { tf::scenario::load_scenario(write_scenario(name, std::string(kMinimal) + extra)); });
  };
  std::string e = error("env-typo.yaml", "reference_envelope: {speed_max_mp: 3}\n");
  EXPECT_NE(e.find("env-typo.yaml:7"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'speed_max_mps'"), std::string::npos) << e;
  e = error("env-range.yaml", "reference_envelope: {speed_max_mps: -1}\n");
  EXPECT_NE(e.find("reference_envelope.speed_max_mps"), std::string::npos) << e;
  e = error("env-volume.yaml", "reference_envelope: {flight_volume_max_ned_m: [1, 1, -40]}\n");
  EXPECT_NE(e.find("flight_volume_max_ned_m[2]"), std::string::npos) << e;
  e = error("ground.yaml", "ground: water\n");
  EXPECT_NE(e.find("ground.yaml:7"), std::string::npos) << e;
  e = error("ground-effect.yaml", "ground: none\nground_effect: {model: conyers}\n");
  EXPECT_NE(e.find("needs the ground plane"), std::string::npos) << e;
  e = error("rotors.yaml", "initial_rotor_speed_radps: [1, 2, 3]\n");
  EXPECT_NE(e.find("initial_rotor_speed_radps"), std::string::npos) << e;
}
