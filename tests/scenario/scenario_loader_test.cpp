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

TEST(ScenarioLoader, SensorSuitePresetsAndOverridesLoad) {
  const auto path = write_scenario("suite.yaml", std::string(kMinimal) +
                                                     "sensor_suite:\n"
                                                     "  imu: {preset: icm42688, sample_rate_hz: 500}\n"
                                                     "  position: {preset: rtk_gnss, latency_s: 0.1,\n"
                                                     "             dropouts: [{from_s: 1, to_s: 1.5}]}\n"
                                                     "  barometer: none\n"
                                                     "  yaw: magnetometer\n"
                                                     "state_source: estimated\n");
  const auto spec = tf::scenario::load_scenario(path);
  ASSERT_TRUE(spec.sensor_suite);
  EXPECT_EQ(spec.state_source, tf::sim::StateSource::kEstimated);
  EXPECT_EQ(spec.sensor_suite->imu.sample_rate_hz, 500.0);
  EXPECT_EQ(spec.sensor_suite->imu.accel_noise_density_mps2_per_sqrt_hz,
            tf::sensors::icm42688_imu().accel_noise_density_mps2_per_sqrt_hz);
  EXPECT_TRUE(spec.sensor_suite->has_position);
  EXPECT_EQ(spec.sensor_suite->position.latency_s, 0.1);
  EXPECT_EQ(spec.sensor_suite->position.position_noise_std_m, tf::sensors::rtk_gnss_position().position_noise_std_m);
  ASSERT_EQ(spec.sensor_suite->position.dropouts.size(), 1u);
  EXPECT_FALSE(spec.sensor_suite->has_barometer);
  EXPECT_TRUE(spec.sensor_suite->has_yaw);
}

TEST(ScenarioLoader, SensorSuiteErrorsNameFileLineAndField) {
  const auto preset = write_scenario("badpreset.yaml", std::string(kMinimal) + "sensor_suite:\n  imu: bmi088\n");
  const auto e1 = config_error_of([&] { tf::scenario::load_scenario(preset); });
  EXPECT_NE(e1.find("badpreset.yaml:8"), std::string::npos) << e1;
  EXPECT_NE(e1.find("got 'bmi088'"), std::string::npos) << e1;

  const auto rate = write_scenario("badrate.yaml", std::string(kMinimal) +
                                                       "sensor_suite:\n  imu: icm42688\n"
                                                       "  position: {preset: rtk_gnss, rate_hz: 7}\n");
  const auto e2 = config_error_of([&] { tf::scenario::load_scenario(rate); });
  EXPECT_NE(e2.find("badrate.yaml:9"), std::string::npos) << e2;  // the position entry
  EXPECT_NE(e2.find("position.rate_hz"), std::string::npos) << e2;

  const auto key = write_scenario("badkey.yaml", std::string(kMinimal) +
                                                     "sensor_suite:\n  imu: {preset: icm42688, gyro_noise: 1}\n");
  const auto e3 = config_error_of([&] { tf::scenario::load_scenario(key); });
  EXPECT_NE(e3.find("badkey.yaml:8"), std::string::npos) << e3;
  EXPECT_NE(e3.find("gyro_noise"), std::string::npos) << e3;

  const auto alone = write_scenario("nosuite.yaml", std::string(kMinimal) + "state_source: estimated\n");
  const auto e4 = config_error_of([&] { tf::scenario::load_scenario(alone); });
  EXPECT_NE(e4.find("nosuite.yaml:7"), std::string::npos) << e4;
  EXPECT_NE(e4.find("needs a sensor_suite"), std::string::npos) << e4;

  const auto period = write_scenario("period.yaml", "name: t\nvehicle: thesis-ch5\nduration_s: 2\n"
                                                    "control_period_s: 0.0015\n"
                                                    "trajectory:\n  - {type: hover, position_ned_m: [0, 0, -5]}\n"
                                                    "sensor_suite: {imu: icm42688}\nstate_source: estimated\n");
  const auto e5 = config_error_of([&] { tf::scenario::load_scenario(period); });
  EXPECT_NE(e5.find("period.yaml:8"), std::string::npos) << e5;
  EXPECT_NE(e5.find("whole number of IMU periods"), std::string::npos) << e5;

  const auto source = write_scenario("source.yaml", std::string(kMinimal) + "state_source: guessed\n");
  const auto e6 = config_error_of([&] { tf::scenario::load_scenario(source); });
  EXPECT_NE(e6.find("source.yaml:7"), std::string::npos) << e6;
  EXPECT_NE(e6.find("truth, measured or estimated"), std::string::npos) << e6;
}
