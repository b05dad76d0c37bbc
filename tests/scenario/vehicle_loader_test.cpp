// Every shipped vehicle file (configs/vehicles/*.yaml) loads into exactly the values of
// its C++ twin in tf::dynamics::presets, and a bad vehicle file is reported with its
// file, line and key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "../support/config_error.hpp"
#include "tf/config/yaml_node.hpp"
#include "tf/dynamics/presets.hpp"
#include "tf/scenario/loaders.hpp"

using tf::testing::config_error_of;

namespace {

namespace fs = std::filesystem;
using tf::dynamics::VehicleParams;

std::string source_dir() {
  const char* dir = std::getenv("TRUSTFLY_SOURCE_DIR");
  return dir ? dir : "";
}

std::string vehicles_dir() { return source_dir() + "/configs/vehicles"; }

// Field-by-field, bit-exact: the YAML text and the C++ literals must be the same numbers.
void expect_identical(const VehicleParams& file, const VehicleParams& preset) {
  EXPECT_EQ(file.mass_kg, preset.mass_kg);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(file.inertia_kgm2(r, c), preset.inertia_kgm2(r, c)) << "inertia_kgm2(" << r << ", " << c << ")";
    }
  }
  EXPECT_EQ(file.gravity_mps2, preset.gravity_mps2);
  EXPECT_EQ(file.moment_arm_m, preset.moment_arm_m);
  EXPECT_EQ(file.rotor.thrust_coefficient_N_per_radps2, preset.rotor.thrust_coefficient_N_per_radps2);
  EXPECT_EQ(file.rotor.torque_coefficient_Nm_per_radps2, preset.rotor.torque_coefficient_Nm_per_radps2);
  EXPECT_EQ(file.rotor.prop_radius_m, preset.rotor.prop_radius_m);
  EXPECT_EQ(file.rotor.min_speed_radps, preset.rotor.min_speed_radps);
  EXPECT_EQ(file.rotor.max_speed_radps, preset.rotor.max_speed_radps);
  EXPECT_EQ(file.rotor.time_constant_up_s, preset.rotor.time_constant_up_s);
  EXPECT_EQ(file.rotor.time_constant_down_s, preset.rotor.time_constant_down_s);
  EXPECT_EQ(file.drag.rotor_drag_coefficient_N_per_mps_per_radps,
            preset.drag.rotor_drag_coefficient_N_per_mps_per_radps);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(file.drag.body_drag_coefficients_N_per_mps2(i), preset.drag.body_drag_coefficients_N_per_mps2(i))
        << "body_drag_coefficients_N_per_mps2[" << i << "]";
  }
  EXPECT_EQ(file.drag.angular_drag_coefficient_Nm_per_radps, preset.drag.angular_drag_coefficient_Nm_per_radps);
}

const std::map<std::string, std::function<VehicleParams()>>& presets_by_file() {
  static const std::map<std::string, std::function<VehicleParams()>> m = {
      {"airsim-quad.yaml", tf::dynamics::presets::airsim_quad},
      {"parrot-mini.yaml", tf::dynamics::presets::parrot_mini},
      {"thesis-ch5.yaml", tf::dynamics::presets::thesis_ch5},
  };
  return m;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A copy of a shipped vehicle file with one line replaced, in a fresh temp directory.
std::string write_variant(const std::string& name, const std::string& from, const std::string& to) {
  const fs::path dir = fs::temp_directory_path() / ("tf-vehicle-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string text = read_text(vehicles_dir() + "/parrot-mini.yaml");
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "'" << from << "' not in parrot-mini.yaml";
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

// 1-based line of the first occurrence of `needle` in the file.
int line_of(const std::string& path, const std::string& needle) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(needle) != std::string::npos) return n;
  }
  return -1;
}

}  // namespace

TEST(VehicleLoader, EveryShippedFileHasACxxTwin) {
  ASSERT_FALSE(source_dir().empty()) << "TRUSTFLY_SOURCE_DIR is not set (ctest sets it)";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(vehicles_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string file = entry.path().filename().string();
    SCOPED_TRACE(file);
    EXPECT_TRUE(presets_by_file().contains(file)) << "no C++ preset for " << file;
    ++count;
  }
  EXPECT_EQ(count, static_cast<int>(presets_by_file().size()));
}

TEST(VehicleLoader, FilesEqualTheirCxxPresetsFieldByField) {
  for (const auto& [file, preset] : presets_by_file()) {
    SCOPED_TRACE(file);
    const VehicleParams loaded = tf::scenario::load_vehicle_file(vehicles_dir() + "/" + file);
    expect_identical(loaded, preset());
    // The name key is the file name without .yaml (README).
    const auto root = tf::config::Node::load_file(vehicles_dir() + "/" + file);
    EXPECT_EQ(root.get<std::string>("name") + ".yaml", file);
  }
}

TEST(VehicleLoader, Ch5VehicleHasAuthorityForScenarioA) {
  // Hover at 8 % of the maximum thrust (the rotor limit must not bind in Ch. 5).
  const auto v = tf::scenario::load_vehicle_file(vehicles_dir() + "/thesis-ch5.yaml");
  const double max_thrust_N = 4.0 * v.rotor.thrust_coefficient_N_per_radps2 * v.rotor.max_speed_radps *
                              v.rotor.max_speed_radps;
  EXPECT_NEAR(v.mass_kg * v.gravity_mps2 / max_thrust_N, 0.08, 0.001);
}

TEST(VehicleLoader, TypoKeyNamesFileLineAndSuggestion) {
  const auto path = write_variant("typo.yaml", "mass_kg: 0.063", "mas_kg: 0.063");
  const auto e = config_error_of([&] { (void)tf::scenario::load_vehicle_file(path); });
  const int line = line_of(path, "mas_kg:");
  ASSERT_GT(line, 0);
  EXPECT_NE(e.find("typo.yaml:" + std::to_string(line) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'mass_kg'"), std::string::npos) << e;
}

TEST(VehicleLoader, TypoInANestedKeyIsAnError) {
  const auto path = write_variant("nested.yaml", "  max_speed_radps:", "  max_sped_radps:");
  const auto e = config_error_of([&] { (void)tf::scenario::load_vehicle_file(path); });
  const int line = line_of(path, "max_sped_radps:");
  ASSERT_GT(line, 0);
  EXPECT_NE(e.find("nested.yaml:" + std::to_string(line) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("max_speed_radps"), std::string::npos) << e;
}

TEST(VehicleLoader, NegativeMassNamesFileLineAndKey) {
  const auto path = write_variant("negative.yaml", "mass_kg: 0.063", "mass_kg: -0.063");
  const auto e = config_error_of([&] { (void)tf::scenario::load_vehicle_file(path); });
  const int line = line_of(path, "mass_kg:");
  ASSERT_GT(line, 0);
  EXPECT_NE(e.find("negative.yaml:" + std::to_string(line) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("mass_kg"), std::string::npos) << e;
  EXPECT_NE(e.find("-0.063"), std::string::npos) << e;
}

TEST(VehicleLoader, ValidateFailureIsReportedInTheFile) {
  // Each entry in range, but J violates the triangle inequality: caught by
  // VehicleParams::validate() and re-reported at the file.
  const auto path = write_variant("triangle.yaml", "[0.0, 0.0, 1.0e-4]", "[0.0, 0.0, 5.0e-4]");
  const auto e = config_error_of([&] { (void)tf::scenario::load_vehicle_file(path); });
  // At inertia_kgm2's value (its first row), not at the top of the file.
  const int line = line_of(path, "inertia_kgm2:") + 1;
  ASSERT_GT(line, 0);
  EXPECT_NE(e.find("triangle.yaml:" + std::to_string(line) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("'inertia_kgm2': inertia_kgm2"), std::string::npos) << e;
}

TEST(VehicleLoader, MaxSpeedBelowMinSpeedIsAnError) {
  const auto path = write_variant("limits.yaml", "max_speed_radps: 2630.665315", "max_speed_radps: 300.0");
  const auto e = config_error_of([&] { (void)tf::scenario::load_vehicle_file(path); });
  // At the line of rotor.max_speed_radps (the field validate() names), said once.
  const int line = line_of(path, "max_speed_radps:");
  ASSERT_GT(line, 0);
  EXPECT_NE(e.find("limits.yaml:" + std::to_string(line) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("'rotor.max_speed_radps': expected"), std::string::npos) << e;
}

TEST(VehicleLoader, MissingRequiredKeyIsNamed) {
  const auto path = write_variant("missing.yaml", "moment_arm_m: 0.04412346", "");
  const auto e = config_error_of([&] { (void)tf::scenario::load_vehicle_file(path); });
  EXPECT_NE(e.find("missing.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("moment_arm_m"), std::string::npos) << e;
}
