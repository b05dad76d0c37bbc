// libs/dataset: the pilot-like generator keeps its limits and is seeded; the (3.1) table
// is computed exactly from run rows; CSV round trip; errors name the file and place.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <filesystem>
#include <fstream>

#include "tf/config/yaml_node.hpp"
#include "tf/dataset/dataset_spec.hpp"
#include "tf/dataset/dataset_statistics.hpp"
#include "tf/dataset/feature_table.hpp"
#include "tf/dataset/pilot_trajectory.hpp"
#include "tf/dataset/stick_trajectory.hpp"
#include "tf/dataset/table_csv.hpp"
#include "tf/dynamics/presets.hpp"

namespace tf::dataset {
namespace {

std::string source_dir() {
  const char* s = std::getenv("TRUSTFLY_SOURCE_DIR");
  return s ? s : ".";
}

TEST(PilotTrajectory, KeepsSpeedAccelerationBoxAndGroundLimits) {
  PilotTrajectoryParams p;
  p.seed = 3;
  p.duration_s = 120;
  p.max_speed_mps = 8;
  p.max_acceleration_mps2 = 9;
  const PilotTrajectory t(p);
  EXPECT_GE(t.duration_s(), p.duration_s);
  double vmax = 0, amax = 0;
  for (double s = 0; s <= t.duration_s(); s += 0.005) {
    const auto r = t.sample(s);
    vmax = std::max(vmax, r.velocity_ned_mps.norm());
    amax = std::max(amax, r.acceleration_ned_mps2.norm());
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(r.position_ned_m[i], p.box_min_ned_m[i] - p.box_margin_m - 1e-6);
      EXPECT_LE(r.position_ned_m[i], p.box_max_ned_m[i] + p.box_margin_m + 1e-6);
    }
    EXPECT_LE(r.position_ned_m.z(), -p.min_altitude_m + 1e-6);
  }
  // Sampled every 10 ms by the generator, 5 ms here: allow 1 % for peaks between samples.
  EXPECT_LE(vmax, 1.01 * p.max_speed_mps);
  EXPECT_LE(amax, 1.01 * p.max_acceleration_mps2);
  EXPECT_GT(vmax, 0.5 * p.max_speed_mps);  // and it is agile, not a crawl
}

TEST(PilotTrajectory, SeededAndSeedSensitive) {
  PilotTrajectoryParams p;
  p.duration_s = 30;
  p.seed = 11;
  const PilotTrajectory a(p), b(p);
  p.seed = 12;
  const PilotTrajectory c(p);
  EXPECT_EQ(a.sample(7.3).position_ned_m, b.sample(7.3).position_ned_m);
  EXPECT_NE(a.sample(7.3).position_ned_m, c.sample(7.3).position_ned_m);
}

TEST(FeatureTable, ForwardDifferencesAnglesAndLabels) {
  const auto vehicle = dynamics::presets::airsim_quad();
  std::vector<sim::StepRecord> rows(12);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].step = k;
    rows[k].time_s = 0.01 * static_cast<double>(k);
    rows[k].truth.velocity_ned_mps = Eigen::Vector3d(1.0 + 0.02 * static_cast<double>(k * k), 0, 0);
    rows[k].truth.angular_velocity_body_radps = Eigen::Vector3d(0, 0.5 * static_cast<double>(k), 0);
    rows[k].truth.position_ned_m = Eigen::Vector3d(0, 0, -3);
    rows[k].command.rotor_speed_cmd_radps = {445.0, 890.0, 0.0, 623.0};
  }
  FeatureOptions o;
  o.sample_period_s = 0.05;
  o.settle_s = 0.0;
  o.altitude_feature = true;
  const auto t = build_feature_table(rows, vehicle, 0.01, o);
  ASSERT_EQ(t.rows(), 3u);  // k = 0, 5, 10 (k = 11 is the last row, without a successor)
  ASSERT_EQ(t.feature_count(), 17u);
  // v_n = 1 + 0.02 k^2: forward difference at k = 5 is 0.02 (36 - 25) / 0.01 = 22.
  EXPECT_NEAR(t.feature(1, column::kAccelerationNed), 22.0, 1e-9);
  EXPECT_NEAR(t.feature(1, column::kAngularAccelBody + 1), 50.0, 1e-9);
  EXPECT_NEAR(t.feature(1, column::kVelocityNed), 1.5, 1e-12);
  EXPECT_NEAR(t.feature(1, column::kCosYaw), 1.0, 1e-12);
  EXPECT_NEAR(t.feature(1, column::kAltitude), 3.0, 1e-12);
  EXPECT_NEAR(t.label(1, 0), 0.25, 1e-12);
  EXPECT_NEAR(t.label(1, 1), 1.0, 1e-12);
  EXPECT_NEAR(t.label(1, 2), 0.0, 1e-12);
  EXPECT_NEAR(t.label(1, 3), 0.49, 1e-12);
}

TEST(FeatureTable, RotorSpeedFeatureAndMeasuredSource) {
  const auto vehicle = dynamics::presets::airsim_quad();
  std::vector<sim::StepRecord> rows(7);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].time_s = 0.01 * static_cast<double>(k);
    rows[k].truth.velocity_ned_mps = Eigen::Vector3d(static_cast<double>(k), 0, 0);
    rows[k].measured.velocity_ned_mps = Eigen::Vector3d(2.0 * static_cast<double>(k), 0, 0);
    rows[k].rotor_speed_radps = {445.0, 890.0, 0.0, 623.0};
    rows[k].command.rotor_speed_cmd_radps = {890.0, 890.0, 890.0, 890.0};
  }
  FeatureOptions o;
  o.settle_s = 0.0;
  o.rotor_speed_feature = true;
  auto t = build_feature_table(rows, vehicle, 0.01, o);
  ASSERT_EQ(t.feature_count(), 20u);
  EXPECT_EQ(t.feature_names[16], "rotor1_sq");
  // (w / w_max)^2 of the rotor's own speed, not of the command (which is 1 for all four).
  EXPECT_NEAR(t.feature(1, 16), 0.25, 1e-12);
  EXPECT_NEAR(t.feature(1, 17), 1.0, 1e-12);
  EXPECT_NEAR(t.feature(1, 18), 0.0, 1e-12);
  EXPECT_NEAR(t.feature(1, 19), 0.49, 1e-12);
  EXPECT_NEAR(t.feature(1, column::kVelocityNed), 5.0, 1e-12);
  EXPECT_NEAR(t.feature(1, column::kAccelerationNed), 100.0, 1e-9);
  o.source = FeatureOptions::Source::kMeasured;
  t = build_feature_table(rows, vehicle, 0.01, o);
  EXPECT_NEAR(t.feature(1, column::kVelocityNed), 10.0, 1e-12);
  EXPECT_NEAR(t.feature(1, column::kAccelerationNed), 200.0, 1e-9);
}

TEST(TableCsv, RoundTripIsExactAndErrorsNameTheCell) {
  FeatureTable t;
  t.feature_names = feature_names(false);
  t.label_names = {"u1", "u2", "u3", "u4"};
  t.time_s = {0.1, 0.15};
  for (std::size_t i = 0; i < 2 * 16; ++i) t.features.push_back(1.0 / 3.0 + static_cast<double>(i));
  t.labels = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
  const auto dir = std::filesystem::temp_directory_path() / ("tf_dataset_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = (dir / "t.csv").string();
  write_table_csv(path, t);
  const auto back = read_table_csv(path);
  EXPECT_EQ(back.features, t.features);
  EXPECT_EQ(back.labels, t.labels);
  EXPECT_EQ(back.feature_names, t.feature_names);

  std::ofstream(dir / "bad.csv") << "time_s,a,u1,u2,u3,u4\n0,1,2,3,4,5\n0,1,x,3,4,5\n";
  try {
    read_table_csv((dir / "bad.csv").string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3:3: column 'u1'"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(DatasetSpec, ShippedFilesLoadAndTyposAreNamed) {
  for (const char* name : {"d1", "d2", "d3"}) {
    const auto spec = load_dataset_spec(source_dir() + "/configs/datasets/" + name + ".yaml");
    EXPECT_EQ(spec.name, name);
    EXPECT_EQ(spec.features.altitude_feature, std::string(name) == "d2");
  }
  for (const char* name : {"d1", "d2", "d3", "d1-sensors"}) {
    const auto spec = load_dataset_spec(source_dir() + "/configs/datasets-nonlinear/" + name + ".yaml");
    EXPECT_TRUE(spec.features.rotor_speed_feature) << name;
    EXPECT_EQ(spec.features.source == FeatureOptions::Source::kMeasured, std::string(name) == "d1-sensors") << name;
  }
  {  // configs/datasets-long: the rotor-speed ablation's flight, 4x as long (docs/pinn.md, "More data")
    const auto longer = load_dataset_spec(source_dir() + "/configs/datasets-long/d1.yaml");
    const auto rotor = load_dataset_spec(source_dir() + "/configs/datasets-ablation/d1-rotor.yaml");
    EXPECT_EQ(longer.name, "d1");
    EXPECT_TRUE(longer.features.rotor_speed_feature);
    EXPECT_DOUBLE_EQ(longer.duration_s(), 4.0 * rotor.duration_s());
  }
  const auto dir = std::filesystem::temp_directory_path() / ("tf_dataset_spec_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "x.yaml") << "name: x\nscenario: nowhere.yaml\ngenerator: {seed: 1}\nsample_perod_s: 0.05\n";
  try {
    load_dataset_spec((dir / "x.yaml").string());
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml:4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sample_perod_s"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(GenerateDataset, D2FliesNearTheGroundWithGroundEffectAndIsDeterministic) {
  auto spec = load_dataset_spec(source_dir() + "/configs/datasets/d2.yaml");
  spec.scale_duration(40.0 / spec.duration_s());  // a short flight keeps the test quick
  const auto a = generate_dataset(spec);
  const auto b = generate_dataset(spec);
  EXPECT_EQ(a.table.features, b.table.features);
  EXPECT_EQ(a.table.labels, b.table.labels);
  ASSERT_GT(a.table.rows(), 700u);  // (40 - 2) s / 0.05 s
  double min_alt = 1e9, max_alt = 0;
  for (std::size_t r = 0; r < a.table.rows(); ++r) {
    min_alt = std::min(min_alt, a.table.feature(r, column::kAltitude));
    max_alt = std::max(max_alt, a.table.feature(r, column::kAltitude));
  }
  EXPECT_GT(min_alt, 0.05);
  EXPECT_LT(max_alt, 1.6);
  ASSERT_EQ(spec.generator_type, DatasetSpec::Generator::kStick);
  EXPECT_LE(a.peak_flown_speed_mps, 1.2 * spec.stick.max_speed_mps);
}

TEST(StickTrajectory, KeepsItsLimitsStaysInTheBoxAndIsConsistent) {
  StickPilotParams p;
  p.seed = 5;
  p.duration_s = 300;
  const StickTrajectory t(p);
  EXPECT_NEAR(t.duration_s(), p.duration_s, StickTrajectory::kStepS);
  double vmax_h = 0, amax_h = 0, vz_up = 0, vz_down = 0;
  double lowest_altitude = 1e9;
  int fast = 0, samples = 0;
  for (double s = 0; s + 0.01 <= t.duration_s(); s += 0.0037) {
    const auto r = t.sample(s);
    const double vh = std::hypot(r.velocity_ned_mps.x(), r.velocity_ned_mps.y());
    vmax_h = std::max(vmax_h, vh);
    amax_h = std::max(amax_h, std::hypot(r.acceleration_ned_mps2.x(), r.acceleration_ned_mps2.y()));
    vz_up = std::max(vz_up, -r.velocity_ned_mps.z());
    vz_down = std::max(vz_down, r.velocity_ned_mps.z());
    lowest_altitude = std::min(lowest_altitude, -r.position_ned_m.z());
    fast += vh > 0.75 * p.max_speed_mps ? 1 : 0;
    ++samples;
    EXPECT_LE(r.jerk_ned_mps3.norm(), p.max_jerk_mps3 + 1e-9);
    for (int i = 0; i < 2; ++i) {  // walls: turned back within a stopping distance
      EXPECT_GE(r.position_ned_m[i], p.box_min_ned_m[i] - 2.0);
      EXPECT_LE(r.position_ned_m[i], p.box_max_ned_m[i] + 2.0);
    }
    // The derivatives are those of the position (central differences, constant jerk).
    const double h = 1e-4;
    const auto a = t.sample(s - h), b = t.sample(s + h);
    if (std::floor((s - h) / StickTrajectory::kStepS) == std::floor((s + h) / StickTrajectory::kStepS)) {
      EXPECT_NEAR(((b.position_ned_m - a.position_ned_m) / (2 * h) - r.velocity_ned_mps).norm(), 0.0, 1e-6);
      EXPECT_NEAR(((b.velocity_ned_mps - a.velocity_ned_mps) / (2 * h) - r.acceleration_ned_mps2).norm(), 0.0, 1e-6);
      EXPECT_NEAR((b.yaw_rad - a.yaw_rad) / (2 * h) - r.yaw_rate_radps, 0.0, 1e-6);
    }
  }
  // The velocity loop never exceeds the stick's range; the reference reaches it.
  EXPECT_LE(vmax_h, p.max_speed_mps + 1e-6);
  EXPECT_GT(vmax_h, 0.95 * p.max_speed_mps);
  EXPECT_LE(amax_h, p.max_acceleration_mps2 + 1e-6);
  EXPECT_GT(amax_h, 0.95 * p.max_acceleration_mps2);
  EXPECT_LE(vz_up, p.max_climb_mps + 1e-6);
  EXPECT_LE(vz_down, p.max_descent_mps + 1e-6);
  EXPECT_GT(lowest_altitude, p.min_altitude_m - 0.5);
  // Continuous flight: a good share of the time above 3/4 of full stick speed.
  EXPECT_GT(fast, samples / 10);
  // Seeded.
  const StickTrajectory same(p);
  EXPECT_EQ(same.sample(123.4).position_ned_m, t.sample(123.4).position_ned_m);
  p.seed = 6;
  EXPECT_NE(StickTrajectory(p).sample(123.4).position_ned_m, t.sample(123.4).position_ned_m);
}

TEST(DatasetStatistics, AffineLabelsFitExactlyAndPccHasTheMixerSign) {
  // Labels affine in the features with a roll combination that is exactly w_dot_x:
  // R^2 = 1, residual 0, PCC(roll) = 1; pitch/yaw combinations are constant (PCC 0).
  FeatureTable t;
  t.feature_names = feature_names(false);
  t.label_names = {"u1", "u2", "u3", "u4"};
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int r = 0; r < 200; ++r) {
    t.time_s.push_back(0.05 * r);
    std::vector<double> x(16);
    for (auto& v : x) v = 0.1 * g(rng);
    x[column::kRoll] = 0.2 * g(rng);
    x[column::kPitch] = 0.2 * g(rng);
    t.features.insert(t.features.end(), x.begin(), x.end());
    const double base = 0.5 + 0.1 * x[column::kAccelerationNed + 2];
    const double roll = 0.01 * x[column::kAngularAccelBody];  // kRollSign = (-1, 1, 1, -1) / 4 each
    for (double s : {-1.0, 1.0, 1.0, -1.0}) t.labels.push_back(base + s * roll / 4.0);
  }
  const auto s = dataset_statistics(t);
  EXPECT_NEAR(s.affine_r2, 1.0, 1e-9);
  EXPECT_NEAR(s.affine_mean_abs_residual, 0.0, 1e-9);
  EXPECT_NEAR(s.pcc_angular_acceleration_vs_command[0], 1.0, 1e-9);
  EXPECT_NEAR(s.saturated_fraction, 0.0, 1e-12);
  EXPECT_GT(s.tilt_deg.max, 0.0);
  EXPECT_LE(s.tilt_deg.p50, s.tilt_deg.p95);
}

}  // namespace
}  // namespace tf::dataset
