// The log decoded and replayed through the rebuilt reservoir gives, bit for bit, the
// features the controller's compensator computed in flight; a wrong seed is caught by
// the fingerprint.
#include <gtest/gtest.h>

#include <filesystem>

#include "tf/runlog/analysis_log.hpp"
#include "esn_flight_log.hpp"
#include "tf/analysis/replay.hpp"
#include "tf/esn/esp_index.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/learning_controller.hpp"

namespace tf::analysis {
namespace {

std::string source(const std::string& rel) { return std::string(std::getenv("TRUSTFLY_SOURCE_DIR")) + "/" + rel; }

struct Flown {
  sim::ScenarioSpec spec;
  testing::EsnFlightLog truth;
  FlightLog decoded;
};

const Flown& flown() {
  static const Flown f = [] {
    Flown r;
    r.spec = scenario::load_scenario(source("tests/analysis/data/esn-wind-pulses.yaml"));
    r.spec.duration_s = 4.0;
    const auto file = std::filesystem::temp_directory_path() / ("analysis_replay_" + std::to_string(getpid()) + ".mcap");
    r.truth = testing::write_esn_flight_log(r.spec, 3, file);
    r.decoded = runlog::read_analysis_log(file, r.spec.vehicle_id);
    std::filesystem::remove(file);
    return r;
  }();
  return f;
}

esn::ReservoirConfig reservoir_config(const sim::ScenarioSpec& spec, std::uint64_t run_seed) {
  const auto c = spec.controllers.make_for_run("esn", sim::ControllerContext{run_seed, spec.control_period_s});
  return dynamic_cast<const sim::LearningController&>(*c).params().reservoir;
}

TEST(Replay, DecodedLogHoldsEveryStepAndSnapshot) {
  const Flown& f = flown();
  EXPECT_EQ(f.decoded.measured.size(), f.truth.steps);
  EXPECT_EQ(f.decoded.snapshots.size(), f.truth.snapshots);
  EXPECT_EQ(f.decoded.disturbances.size(), f.truth.steps);
  EXPECT_GT(f.truth.snapshots, f.truth.steps / 2);  // retrained every step after the first few
  for (const LoggedSnapshot& s : f.decoded.snapshots) EXPECT_EQ(s.reservoir_fingerprint, f.truth.reservoir_fingerprint);
}

TEST(Replay, LayerStatesEqualTheInFlightFeaturesBitForBit) {
  const Flown& f = flown();
  const esn::DeepReservoir reservoir(reservoir_config(f.spec, 3));
  EXPECT_NO_THROW(check_fingerprint(f.decoded, reservoir));
  const Eigen::MatrixXd inputs = reservoir_inputs(f.decoded);
  EXPECT_EQ(inputs, f.truth.inputs);
  const std::vector<Eigen::MatrixXd> states = layer_states(reservoir, inputs);
  ASSERT_EQ(states.size(), 5u);
  for (std::size_t k = 0; k < f.truth.features.size(); ++k) {
    for (int l = 0; l < 5; ++l) {
      const Eigen::VectorXd in_flight = f.truth.features[k].segment(20 * l, 20);
      ASSERT_EQ(states[static_cast<std::size_t>(l)].row(static_cast<Eigen::Index>(k)).transpose(), in_flight)
          << "step " << k << " layer " << l + 1;
    }
  }
}

TEST(Replay, ReadoutSeriesIsTheSnapshotsInOrder) {
  const Flown& f = flown();
  const ReadoutSeries r = readout_series(f.decoded);
  ASSERT_EQ(static_cast<std::uint64_t>(r.rows.rows()), f.truth.snapshots);
  EXPECT_EQ(r.rows.cols(), 6 * 101);
  for (std::size_t i = 1; i < r.version.size(); ++i) EXPECT_GT(r.version[i], r.version[i - 1]);
  const LoggedSnapshot& last = f.decoded.snapshots.back();
  EXPECT_EQ(r.rows.row(r.rows.rows() - 1)(605), last.weights_rowmajor[605]);
}

TEST(Replay, AnotherRunSeedIsAFingerprintMismatch) {
  const Flown& f = flown();
  const esn::DeepReservoir wrong(reservoir_config(f.spec, 4));
  try {
    check_fingerprint(f.decoded, wrong);
    FAIL() << "expected FingerprintMismatch";
  } catch (const FingerprintMismatch& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("reservoir_fingerprint " + hex_fingerprint(f.truth.reservoir_fingerprint)), std::string::npos)
        << what;
    EXPECT_NE(what.find(hex_fingerprint(wrong.fingerprint())), std::string::npos) << what;
  }
}

TEST(Replay, GapsInTheMeasuredStatesAreRefused) {
  FlightLog log = flown().decoded;
  log.measured.erase(log.measured.begin() + 10);
  log.measured_time_s.erase(log.measured_time_s.begin() + 10);
  try {
    log.sort_and_check();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("step 9 followed by 11"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tf::analysis
