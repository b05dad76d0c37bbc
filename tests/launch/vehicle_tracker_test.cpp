// One vehicle as the launcher measures it (tf/launch/vehicle_tracker.hpp): its metrics
// equal the embedded run's bit for bit, also when its first states are flown again after
// the run; restarts and gaps; the controller's fault counters; fallbacks from heartbeats.
#include <gtest/gtest.h>

#include "../support/paths.hpp"
#include "tf/launch/vehicle_tracker.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/embedded_run.hpp"

using tf::launch::ControllerReport;
using tf::launch::VehicleTracker;

namespace {

tf::sim::ScenarioSpec short_table_5_2_a() {
  auto spec = tf::scenario::load_scenario(tf::testing::source_path("configs/scenarios/thesis-5.6.3.yaml"));
  spec.duration_s = 0.5;
  return spec;
}

bool same(const tf::sim::TrackingMetrics& a, const tf::sim::TrackingMetrics& b) {
  return a.mae_m == b.mae_m && a.rmse_m == b.rmse_m && a.max_error_m == b.max_error_m &&
         a.final_error_m == b.final_error_m;
}

}  // namespace

TEST(VehicleTracker, MetricsEqualTheEmbeddedRunAlsoWithItsFirstStatesFlownAgain) {
  const auto spec = short_table_5_2_a();
  const auto run = tf::sim::run_embedded(spec, "nominal", 7);
  VehicleTracker whole(spec, 7), late(spec, 7);
  for (const auto& row : run.rows) whole.add_state(row.step, row.time_s, row.truth, 0.0);
  // The launcher's reader matched at step 6: steps 0..5 come from complete_prefix.
  for (std::size_t k = 6; k < run.rows.size(); ++k) late.add_state(run.rows[k].step, run.rows[k].time_s, run.rows[k].truth, 0.0);
  EXPECT_EQ(late.missing_states(), 6u);
  const auto prefix = late.complete_prefix("nominal", true);
  ASSERT_EQ(prefix.size(), 6u);
  EXPECT_EQ(prefix.front().step, 0u);
  EXPECT_EQ(late.reconstructed_states(), 6u);
  EXPECT_EQ(late.missing_states(), 0u);
  EXPECT_EQ(late.states(), run.rows.size());
  EXPECT_TRUE(same(whole.metrics(), run.metrics));
  EXPECT_TRUE(same(late.metrics(), run.metrics));
  // A received state 6 one nanometre off is not the run flown here: nothing is filled in.
  VehicleTracker wrong(spec, 7);
  auto off = run.rows[6].truth;
  off.position_ned_m.x() += 1e-9;
  wrong.add_state(6, run.rows[6].time_s, off, 0.0);
  for (std::size_t k = 7; k < run.rows.size(); ++k) wrong.add_state(run.rows[k].step, run.rows[k].time_s, run.rows[k].truth, 0.0);
  EXPECT_TRUE(wrong.complete_prefix("nominal", true).empty());
  EXPECT_EQ(wrong.missing_states(), 6u);
}

TEST(VehicleTracker, RestartStartsTheMetricsOverAndGapsAreCounted) {
  const auto spec = short_table_5_2_a();
  const auto run = tf::sim::run_embedded(spec, "nominal", 7);
  VehicleTracker t(spec, 7);
  for (std::size_t k = 0; k < 10; ++k) t.add_state(k, run.rows[k].time_s, run.rows[k].truth, 0.1 * static_cast<double>(k));
  EXPECT_DOUBLE_EQ(t.wall_s(), 0.9);
  t.add_state(0, run.rows[0].time_s, run.rows[0].truth, 2.0);
  EXPECT_EQ(t.plant_restarts(), 1u);
  EXPECT_EQ(t.states(), 1u);
  t.add_state(3, run.rows[3].time_s, run.rows[3].truth, 2.1);
  EXPECT_EQ(t.missing_states(), 2u);
}

TEST(VehicleTracker, FaultCountersKeepTheLargestAndFallbacksAreCountedOncePerEpisode) {
  const auto spec = short_table_5_2_a();
  VehicleTracker t(spec, 7);
  ControllerReport r;
  r.controller_id = "esn";
  r.snapshots_applied = 10;
  r.snapshots_rejected = 3;
  r.last_snapshot_reject_reason = "stale";
  r.reports_foreign = 2;
  t.add_status(r);
  ControllerReport older = r;  // a status that arrived late
  older.snapshots_rejected = 1;
  older.last_snapshot_reject_reason = "not newer";
  older.reports_foreign = 1;
  t.add_status(older);
  EXPECT_EQ(t.controller_id(), "esn");
  EXPECT_EQ(t.faults().snapshots_rejected, 3u);
  EXPECT_EQ(t.faults().last_snapshot_reject_reason, "stale");
  EXPECT_EQ(t.faults().reports_foreign, 2u);
  for (const char* detail : {"lockstep", "fallback to the base law: stale", "fallback to the base law: stale",
                             "lockstep", "fallback to the base law: learner lost"})
    t.add_heartbeat_detail(42, detail);
  t.add_heartbeat_detail(43, "lockstep");  // another service of the vehicle: no effect
  t.add_heartbeat_detail(42, "fallback to the base law: learner lost");
  EXPECT_EQ(t.faults().fallbacks_seen, 2u);
}
