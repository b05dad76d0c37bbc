// Table 5.2 scenario A (configs/scenarios/thesis-5.6.3.yaml) flown in one process with
// the nominal controller reproduces the thesis's MAE in x and y within 25 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim_test_support.hpp"

namespace {

TEST(ThesisCh5, NominalScenarioAMatchesTable52) {
  const auto spec = tf::sim::test::load_shipped_scenario("thesis-5.6.3");
  const tf::sim::PublishedResult* thesis = nullptr;
  for (const auto& p : spec.published_results) {
    if (p.controller == "nominal") thesis = &p;
  }
  ASSERT_NE(thesis, nullptr);
  const auto run = tf::sim::run_embedded(spec, "nominal", spec.seed);
  ASSERT_TRUE(run.metrics.finite);
  // We see 0.503 / 0.310 / 0.027 m against the thesis's 0.495 / 0.297 / 0.034 m.
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(run.metrics.mae_m[i], thesis->mae_m[i], 0.25 * thesis->mae_m[i]) << "axis " << i;
  }
  // Altitude: the rotor limits (2500 rad/s) no longer bind; the thesis has 0.034 m.
  EXPECT_LT(run.metrics.mae_m[2], 0.1);
  double max_speed_radps = 0.0;
  for (const auto& r : run.rows) {
    for (double w : r.rotor_speed_radps) max_speed_radps = std::max(max_speed_radps, w);
  }
  EXPECT_LT(max_speed_radps, spec.vehicle.rotor.max_speed_radps);
}

}  // namespace
