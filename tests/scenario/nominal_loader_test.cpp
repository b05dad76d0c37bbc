// controllers.nominal.compensation_rate_filter_s: present switches the compensation-rate
// feed-forward on with that filter constant; absent leaves it off; out of range is an
// error at its line naming the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "tf/control/nominal_geometric_controller.hpp"
#include "tf/scenario/scenario_loader.hpp"

namespace {

std::string write_scenario(const std::string& name, const std::string& nominal_block) {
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
                         "  nominal:\n"
                         "    preset: thesis_ch5\n"
                      << nominal_block;
  return file.string();
}

tf::control::NominalGeometricParams nominal_params(const std::string& path) {
  const auto spec = tf::scenario::load_scenario(path);
  const auto controller = spec.controllers.make("nominal");
  const auto* nominal = dynamic_cast<const tf::control::NominalGeometricController*>(controller.get());
  if (!nominal) throw std::runtime_error("the nominal factory did not make a NominalGeometricController");
  return nominal->params();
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
