// `trustfly analyze` end to end on a log of an embedded esn flight: the files it writes,
// the ESP index against tf::esn::esp_index on the in-flight inputs, repeatability, the
// fingerprint error and a damaged file.
#include <gtest/gtest.h>

#include <cstdlib>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../support/shell_command.hpp"
#include "esn_flight_log.hpp"
#include "tf/esn/esp_index.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/learning_controller.hpp"

namespace fs = std::filesystem;

namespace tf::analysis {
namespace {

std::string source(const std::string& rel) { return std::string(std::getenv("TRUSTFLY_SOURCE_DIR")) + "/" + rel; }
std::string binary(const std::string& rel) { return std::string(std::getenv("TRUSTFLY_BINARY_DIR")) + "/" + rel; }

struct Output {
  int exit_code = -1;
  std::string text;  // stdout and stderr
};

Output run(const std::string& args) {
  const std::string command = binary("services/trustfly/trustfly") + " --log-level warn analyze " + args + " 2>&1";
  const auto r = tf::testing::run_shell(command);
  return {r.exit_code, r.output};
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Rows of a CSV as numbers, header skipped.
std::vector<std::vector<double>> rows_of(const fs::path& file, std::string* header = nullptr) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  if (header) *header = line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

class AnalyzeCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("analyze_cli_" + std::to_string(getpid())));
    fs::create_directories(*dir_);
    scenario_ = new std::string(source("tests/analysis/data/esn-wind-pulses.yaml"));
    sim::ScenarioSpec spec = scenario::load_scenario(*scenario_);
    spec.duration_s = 10.0;  // 501 states, ~500 snapshots: every embedding exact
    flight_ = new testing::EsnFlightLog(testing::write_esn_flight_log(spec, 3, *dir_ / "flight.mcap"));
    const auto c = spec.controllers.make_for_run("esn", sim::ControllerContext{3, spec.control_period_s});
    reservoir_ = new esn::DeepReservoir(dynamic_cast<const sim::LearningController&>(*c).params().reservoir);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete scenario_;
    delete flight_;
    delete reservoir_;
  }
  static std::string args(const std::string& out, const std::string& extra = "", int seed = 5) {
    return (*dir_ / "flight.mcap").string() + " --out " + (*dir_ / out).string() + " --scenario " + *scenario_ +
           " --run-seed 3 --seed " + std::to_string(seed) + " --iterations 400 --initial-conditions 4 " + extra;
  }
  static fs::path* dir_;
  static std::string* scenario_;
  static testing::EsnFlightLog* flight_;
  static esn::DeepReservoir* reservoir_;
};
fs::path* AnalyzeCli::dir_ = nullptr;
std::string* AnalyzeCli::scenario_ = nullptr;
testing::EsnFlightLog* AnalyzeCli::flight_ = nullptr;
esn::DeepReservoir* AnalyzeCli::reservoir_ = nullptr;

TEST_F(AnalyzeCli, WritesEspAndTsneFilesThatMatchIndependentResults) {
  const Output o = run(args("a"));
  ASSERT_EQ(o.exit_code, 0) << o.text;
  const fs::path out = *dir_ / "a";
  for (const char* name : {"summary.txt", "esp_index.csv", "esp_layer1.csv", "esp_layer5.csv", "tsne_readout.csv",
                           "tsne_layer1.csv", "tsne_layer5.csv", "tsne_kl.csv", "esp_trajectories.png", "tsne.png",
                           "tsne_readout.png", "tsne_layer3.png"}) {
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  for (const char* png : {"esp_trajectories.png", "tsne.png", "tsne_readout.png"}) {
    EXPECT_EQ(slurp(out / png).substr(1, 3), "PNG") << png;
  }
  // (5.13) from the in-flight inputs, independently of the log and the replay.
  esn::EspOptions esp;
  esp.initial_conditions = 4;
  esp.seed = 5;
  const esn::EspReport expected = esn::esp_index(*reservoir_, flight_->inputs, esp);
  const auto esp_rows = rows_of(out / "esp_index.csv");
  ASSERT_EQ(esp_rows.size(), 5u);
  for (std::size_t l = 0; l < 5; ++l) {
    EXPECT_NEAR(esp_rows[l][1], expected.index_per_layer[l], 1e-14 + 1e-12 * expected.index_per_layer[l]);
    EXPECT_NEAR(esp_rows[l][2], expected.spectral_radius_per_layer[l], 1e-12);
    EXPECT_LT(esp_rows[l][1], 0.5) << "layer " << l + 1 << ": rho 0.9 should wash out";
  }
  std::string header;
  const auto readout = rows_of(out / "tsne_readout.csv", &header);
  EXPECT_EQ(header, "step,sim_time_s,version,wind_force_N,tsne_x,tsne_y");
  EXPECT_EQ(readout.size(), flight_->snapshots);
  const auto layer = rows_of(out / "tsne_layer2.csv", &header);
  EXPECT_EQ(header, "step,sim_time_s,wind_force_N,tsne_x,tsne_y");
  EXPECT_EQ(layer.size(), flight_->steps - 2);  // the washout (2 steps) left out
  EXPECT_NE(o.text.find("wind_force_N"), std::string::npos) << o.text;
}

TEST_F(AnalyzeCli, SameSeedSameFiles) {
  ASSERT_EQ(run(args("b1", "--no-plots")).exit_code, 0);
  ASSERT_EQ(run(args("b2", "--no-plots")).exit_code, 0);
  for (const char* name : {"esp_index.csv", "esp_layer3.csv", "tsne_readout.csv", "tsne_layer4.csv", "tsne_kl.csv"}) {
    EXPECT_EQ(slurp(*dir_ / "b1" / name), slurp(*dir_ / "b2" / name)) << name;
  }
  ASSERT_EQ(run(args("b3", "--no-plots", 6)).exit_code, 0);
  EXPECT_NE(slurp(*dir_ / "b1" / "tsne_readout.csv"), slurp(*dir_ / "b3" / "tsne_readout.csv"));
}

TEST_F(AnalyzeCli, WrongRunSeedNamesTheFingerprintsAndTheMatchingSeed) {
  const Output o = run((*dir_ / "flight.mcap").string() + " --out " + (*dir_ / "c").string() + " --scenario " +
                       *scenario_ + " --run-seed 4 --no-plots");
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.text.find("reservoir_fingerprint"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("pass --run-seed 3"), std::string::npos) << o.text;
}

TEST_F(AnalyzeCli, ScenarioAndRunSeedComeFromTheMetadataOfASimLog) {
  // trustfly sim --out records the scenario and seed; analyze needs nothing else, and the
  // reservoir it rebuilds from them matches the logged snapshots' fingerprint.
  const fs::path sim_dir = *dir_ / "sim";
  const std::string sim = binary("services/trustfly/trustfly") + " --log-level warn sim " +
                          source("configs/scenarios/thesis-5.6.3.yaml") +
                          " --controller esn --seeds 1 --seed 2 --duration 4 --out " + sim_dir.string() + " > /dev/null";
  ASSERT_EQ(std::system(sim.c_str()), 0) << sim;
  const Output out = run((sim_dir / "run.mcap").string() + " --out " + (*dir_ / "m").string() + " --no-plots");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  const std::string summary = slurp(*dir_ / "m" / "summary.txt");
  EXPECT_NE(summary.find("run seed 2"), std::string::npos) << summary;
}

TEST_F(AnalyzeCli, DamagedLogAndMissingScenarioAreClearErrors) {
  const std::string bytes = slurp(*dir_ / "flight.mcap");
  {
    std::ofstream cut(*dir_ / "cut.mcap", std::ios::binary);
    cut.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  }
  const Output damaged = run((*dir_ / "cut.mcap").string() + " --out " + (*dir_ / "d").string() + " --scenario " +
                             *scenario_ + " --no-plots");
  EXPECT_NE(damaged.exit_code, 0);
  EXPECT_NE(damaged.text.find("cut.mcap"), std::string::npos) << damaged.text;
  const Output no_scenario = run((*dir_ / "flight.mcap").string() + " --out " + (*dir_ / "e").string());
  EXPECT_NE(no_scenario.exit_code, 0);
  // This log carries no scenario metadata (the test writer records topics only).
  EXPECT_NE(no_scenario.text.find("no trustfly_run metadata"), std::string::npos) << no_scenario.text;
  EXPECT_NE(no_scenario.text.find("pass --scenario"), std::string::npos) << no_scenario.text;
  const Output few_points = run(args("f", "--no-plots --perplexity 600"));  // ~500 snapshots
  EXPECT_NE(few_points.exit_code, 0);
  EXPECT_NE(few_points.text.find("t-SNE of the readout weights"), std::string::npos) << few_points.text;
  EXPECT_NE(few_points.text.find("tsne.perplexity"), std::string::npos) << few_points.text;
}

}  // namespace
}  // namespace tf::analysis
