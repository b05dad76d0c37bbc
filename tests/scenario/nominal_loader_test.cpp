// controllers.nominal.compensation_rate_filter_s: present switches the compensation-rate
// feed-forward on with that filter constant; absent leaves it off; out of range is an
// error at its line naming the key. The declared gain keys (kNominalGainDesignFields,
// kAdaptiveFields, kAdaptiveGainDesignFields) design the same gains as a direct call and
// are refused at their line with their range.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "../support/config_error.hpp"
#include "tf/control/adaptive_geometric_controller.hpp"
#include "tf/control/nominal_geometric_controller.hpp"
#include "tf/scenario/scenario_loader.hpp"

namespace {

// `controllers_block`: the lines under `controllers:`.
std::string write_controllers(const std::string& name, const std::string& controllers_block) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("tf-nominal-loader-test-" + std::to_string(::getpid()));
  fs::create_directories(root / "scenarios");
  fs::create_directories(root / "vehicles");
  fs::copy_file(std::string(std::getenv("TRUSTFLY_SOURCE_DIR")) + "/configs/vehicles/thesis-ch5.yaml",
                root / "vehicles" / "thesis-ch5.yaml", fs::copy_options::overwrite_existing);
  const fs::path file = root / "scenarios" / name;
  std::ofstream(file) << "name: t\n"
                         "vehicle: thesis-ch5\n"
                         "duration_s: 2\n"
                         "control_period_s: 0.02\n"
                         "trajectory:\n"
                         "  - {type: hover, position_ned_m: [0, 0, -5]}\n"
                         "controllers:\n"
                      << controllers_block;
  return file.string();
}

std::string write_scenario(const std::string& name, const std::string& nominal_block) {
  return write_controllers(name, "  nominal:\n    preset: thesis_ch5\n" + nominal_block);
}

template <class Law>
auto params_of(const std::string& path, const std::string& name) {
  const auto spec = tf::scenario::load_scenario(path);
  const auto controller = spec.controllers.make(name);
  const auto* law = dynamic_cast<const Law*>(controller.get());
  if (!law) throw std::runtime_error("the factory did not make the expected law for '" + name + "'");
  return law->params();
}

tf::control::NominalGeometricParams nominal_params(const std::string& path) {
  return params_of<tf::control::NominalGeometricController>(path, "nominal");
}

}  // namespace

TEST(NominalLoader, CompensationRateFeedForwardIsOffUnlessTheKeyIsGiven) {
  const auto off = nominal_params(write_scenario("off.yaml", ""));
  EXPECT_FALSE(off.feed_forward_compensation_rate);
  const auto on = nominal_params(write_scenario("on.yaml", "    compensation_rate_filter_s: 0.05\n"));
  EXPECT_TRUE(on.feed_forward_compensation_rate);
  EXPECT_DOUBLE_EQ(on.compensation_rate_filter_s, 0.05);
  EXPECT_DOUBLE_EQ(on.Kr_Nm_per_rad(0, 0), 50.0);  // the preset's gains are kept
}

TEST(NominalLoader, NegativeFilterConstantIsAnErrorAtItsLine) {
  const auto path = write_scenario("bad.yaml", "    compensation_rate_filter_s: -0.1\n");
  try {
    tf::scenario::load_scenario(path);
    FAIL() << "a negative filter constant was accepted";
  } catch (const tf::config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:10"), std::string::npos) << what;
    EXPECT_NE(what.find("compensation_rate_filter_s"), std::string::npos) << what;
  }
}

TEST(GainLoader, BandwidthsDesignTheGainsLikeForVehicle) {
  const auto p = nominal_params(write_controllers("bw.yaml", "  nominal: {position_bandwidth_radps: 2.5}\n"));
  const auto vehicle = tf::scenario::load_scenario(write_controllers("plain.yaml", "  default: nominal\n")).vehicle;
  const auto direct = tf::control::NominalGeometricParams::for_vehicle(vehicle.mass_kg, vehicle.inertia_kgm2, 2.5, 10.0);
  EXPECT_DOUBLE_EQ(p.Kp_N_per_m(0, 0), direct.Kp_N_per_m(0, 0));
  EXPECT_DOUBLE_EQ(p.Kr_Nm_per_rad(1, 1), direct.Kr_Nm_per_rad(1, 1));

  using tf::control::AdaptiveGeometricController;
  using tf::control::AdaptiveGeometricParams;
  const auto a = params_of<AdaptiveGeometricController>(
      write_controllers("ad.yaml", "  adaptive: {attitude_bandwidth_radps: 8, gamma_mass: 0.01}\n"), "adaptive");
  // position_gain_per_s follows the given attitude bandwidth; gamma_mass replaces the designed one.
  EXPECT_DOUBLE_EQ(a.Kp_per_s(0, 0), AdaptiveGeometricParams::recommended_position_gain_per_s(8.0));
  EXPECT_DOUBLE_EQ(a.Kr_Nm_per_rad(0, 0), 64.0 * vehicle.inertia_kgm2(0, 0));
  EXPECT_DOUBLE_EQ(a.gamma_mass, 0.01);
}

TEST(GainLoader, OutOfRangeGainKeysAreErrorsAtTheirLine) {
  using tf::testing::config_error_of;
  const auto load = [](const std::string& name, const std::string& block) {
    return config_error_of([&] { (void)tf::scenario::load_scenario(write_controllers(name, block)); });
  };
  const std::string gamma = load("gamma.yaml", "  adaptive:\n    gamma_mass: 0\n");
  EXPECT_NE(gamma.find("gamma.yaml:9:"), std::string::npos) << gamma;
  EXPECT_NE(gamma.find("'controllers.adaptive.gamma_mass': expected a number in (0, 1e+06], got 0"), std::string::npos)
      << gamma;
  const std::string bw = load("bw-bad.yaml", "  nominal:\n    attitude_bandwidth_radps: 5000\n");
  EXPECT_NE(bw.find("bw-bad.yaml:9:"), std::string::npos) << bw;
  EXPECT_NE(bw.find("'controllers.nominal.attitude_bandwidth_radps': expected a number in [0.1, 1000]"),
            std::string::npos)
      << bw;
  const std::string inertia = load("j.yaml", "  adaptive:\n    inertia_max_diag_kgm2: [1, -1, 1]\n");
  EXPECT_NE(inertia.find("j.yaml:9:"), std::string::npos) << inertia;
  EXPECT_NE(inertia.find("expected a number > 0, got -1"), std::string::npos) << inertia;
  const std::string typo = load("typo.yaml", "  adaptive:\n    gama_mass: 1\n");
  EXPECT_NE(typo.find("did you mean 'gamma_mass'"), std::string::npos) << typo;
}
