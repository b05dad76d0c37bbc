// Closed loop on the onboard estimator (libs/estimation) through run_embedded, from the
// shipped *-sensors scenarios.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_support.hpp"
#include "tf/math/so3.hpp"

namespace tf::sim {
namespace {

struct EstimateError {
  double position_rms_m = 0.0;
  double velocity_rms_mps = 0.0;
  double attitude_max_rad = 0.0;
};

/// Over rows from t0_s on (the filter starts with an error drawn from its initial
/// covariance: 10 mrad tilt, 20 mrad yaw).
EstimateError estimate_error(const std::vector<StepRecord>& rows, double t0_s) {
  EstimateError e;
  std::size_t n = 0;
  for (const auto& r : rows) {
    if (r.time_s < t0_s) continue;
    ++n;
    e.position_rms_m += (r.measured.position_ned_m - r.truth.position_ned_m).squaredNorm();
    e.velocity_rms_mps += (r.measured.velocity_ned_mps - r.truth.velocity_ned_mps).squaredNorm();
    e.attitude_max_rad =
        std::max(e.attitude_max_rad, math::rotation_angle_between(r.measured.R_ned_from_body, r.truth.R_ned_from_body));
  }
  e.position_rms_m = std::sqrt(e.position_rms_m / static_cast<double>(n));
  e.velocity_rms_mps = std::sqrt(e.velocity_rms_mps / static_cast<double>(n));
  return e;
}

TEST(EstimatedFlight, ControllersGetTheEstimateNotTheTruth) {
  ScenarioSpec spec = test::load_shipped_scenario("thesis-5.6.3-sensors");
  spec.duration_s = 10.0;
  const RunResult run = run_embedded(spec, "nominal", 1);
  const EstimateError e = estimate_error(run.rows, 2.0);
  // Noise reaches the controllers ...
  EXPECT_GT(e.position_rms_m, 1e-4);
  EXPECT_GT(e.velocity_rms_mps, 1e-4);
  // ... at the level RTK GNSS + a MEMS IMU support (1-2 cm fixes at 10 Hz).
  EXPECT_LT(e.position_rms_m, 0.03);
  EXPECT_LT(e.velocity_rms_mps, 0.05);
  EXPECT_LT(e.attitude_max_rad, 0.01);
}

TEST(EstimatedFlight, SameSeedSameFlightOtherSeedOtherNoise) {
  ScenarioSpec spec = test::load_shipped_scenario("thesis-5.6.3-sensors");
  spec.duration_s = 2.0;
  const RunResult a = run_embedded(spec, "esn", 3);
  const RunResult b = run_embedded(spec, "esn", 3);
  const RunResult c = run_embedded(spec, "esn", 4);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_EQ(a.rows[i].truth.position_ned_m, b.rows[i].truth.position_ned_m) << i;
    ASSERT_EQ(a.rows[i].measured.R_ned_from_body, b.rows[i].measured.R_ned_from_body) << i;
  }
  EXPECT_NE(a.rows.back().measured.position_ned_m, c.rows.back().measured.position_ned_m);
}

TEST(EstimatedFlight, TruthOverrideFliesTheTrueStateScenarioBitForBit) {
  // The sensor suite alone changes nothing when the controllers fly on the truth.
  ScenarioSpec with_suite = test::load_shipped_scenario("thesis-5.6.3-sensors");
  with_suite.state_source = StateSource::kTruth;
  with_suite.duration_s = 4.0;
  ScenarioSpec plain = test::load_shipped_scenario("thesis-5.6.3");
  plain.duration_s = 4.0;
  const RunResult a = run_embedded(with_suite, "nominal", 1);
  const RunResult b = run_embedded(plain, "nominal", 1);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_EQ(a.rows[i].truth.position_ned_m, b.rows[i].truth.position_ned_m) << i;
  }
}

TEST(EstimatedFlight, EsnKeepsFiveTimesOverNominalOnTable52AWithTheEstimator) {
  const ScenarioSpec spec = test::load_shipped_scenario("thesis-5.6.3-sensors");
  for (std::uint64_t seed : {1u, 2u}) {
    const RunResult nominal = run_embedded(spec, "nominal", seed);
    const RunResult esn = run_embedded(spec, "esn", seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_LT(5.0 * esn.metrics.mae_m[0], nominal.metrics.mae_m[0]);
    EXPECT_LT(5.0 * esn.metrics.mae_m[1], nominal.metrics.mae_m[1]);
    EXPECT_LT(esn.metrics.mae_m[2], nominal.metrics.mae_m[2]);
  }
}

}  // namespace
}  // namespace tf::sim
