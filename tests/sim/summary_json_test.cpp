// sim::summary_json, the object `trustfly sim --json`, `trustfly report --json` and
// `trustfly up --json` print: it holds what the text table shows (the metrics, the
// per-span MAE of report_spans, the published results of the controller) and survives
// names with control characters.
#include <gtest/gtest.h>

#include <numbers>

#include <nlohmann/json.hpp>

#include "tf/sim/summary.hpp"

namespace tf::sim {
namespace {

/// A run whose position error is `error_m` north before t = 1 s and 3 error_m after.
RunResult run_with_error(double error_m) {
  RunResult r;
  r.controller = "esn";
  for (int k = 0; k <= 20; ++k) {
    StepRecord row;
    row.time_s = 0.1 * k;
    row.truth.position_ned_m = Eigen::Vector3d(row.time_s < 1.0 ? error_m : 3 * error_m, 0, 0);
    row.reference_position_ned_m = Eigen::Vector3d::Zero();
    r.rows.push_back(row);
  }
  r.metrics = tracking_metrics(r.rows);
  return r;
}

TEST(SummaryJson, HoldsSpansAndPublishedResultsAndParses) {
  ScenarioSpec spec;
  spec.name = "name with \"quotes\", a tab\t, a newline\n and \x01";
  spec.duration_s = 2.0;
  spec.report_spans = {{0.0, 1.0, "first"}, {1.0, 5.0, "second\x02"}};
  spec.published_results = {{"esn", {0.1, 0.2, 0.3}, "thesis Table 5.2"}, {"fnn", {1, 2, 3}, "other"}};
  const std::vector<RunResult> runs{run_with_error(0.5)};
  const std::vector<ControllerSummary> summaries{summarize(spec, "esn", runs)};
  const std::vector<SpanMae> spans{span_mae(spec.report_spans, "esn", runs)};

  const auto list = nlohmann::json::parse(format_json(spec, summaries, spans));
  ASSERT_EQ(list.size(), 1u);
  const auto& o = list.at(0);
  EXPECT_EQ(o.at("scenario").get<std::string>(), spec.name);
  EXPECT_EQ(o.at("controller"), "esn");
  EXPECT_EQ(o.at("mae_m").get<std::vector<double>>(), std::vector<double>(summaries[0].mae_m.begin(), summaries[0].mae_m.end()));
  EXPECT_EQ(o.at("steps").get<std::uint64_t>(), summaries[0].steps);
  EXPECT_TRUE(o.at("all_finite").get<bool>());

  ASSERT_EQ(o.at("spans").size(), 2u);
  EXPECT_EQ(o.at("spans").at(0).at("label"), "first");
  EXPECT_EQ(o.at("spans").at(1).at("label").get<std::string>(), "second\x02");
  EXPECT_EQ(o.at("spans").at(1).at("to_s").get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(o.at("spans").at(0).at("mae_m").at(0).get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(o.at("spans").at(1).at("mae_m").at(0).get<double>(), 1.5);
  EXPECT_EQ(o.at("spans").at(1).at("mae_m").at(1).get<double>(), 0.0);

  // Only the results published for this controller.
  ASSERT_EQ(o.at("published").size(), 1u);
  EXPECT_EQ(o.at("published").at(0).at("source"), "thesis Table 5.2");
  EXPECT_EQ(o.at("published").at(0).at("mae_m").get<std::vector<double>>(), (std::vector<double>{0.1, 0.2, 0.3}));
}

TEST(SummaryJson, ASpanWithoutStepsIsNullNotAnInvalidNumber) {
  ScenarioSpec spec;
  spec.report_spans = {{10.0, 20.0, "after the run"}};
  const std::vector<RunResult> runs{run_with_error(0.5)};
  const auto list = nlohmann::json::parse(
      format_json(spec, {summarize(spec, "esn", runs)}, {span_mae(spec.report_spans, "esn", runs)}));
  EXPECT_TRUE(list.at(0).at("spans").at(0).at("mae_m").at(0).is_null());
  EXPECT_TRUE(list.at(0).at("published").empty());
}

// The launcher learns of a crash only from the plant's heartbeat text: the text must
// read back as the crash it was written from (to the precision printed).
TEST(CrashText, ReadsBackWhatItWrote) {
  const dynamics::Crash crash{12.3456, 9.876, 0.7};
  const auto back = parse_crash_text(crash_text(crash) + "; 1001 steps, 0 overruns");
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->time_s, 12.3456, 5e-4);
  EXPECT_NEAR(back->impact_speed_mps, 9.876, 5e-3);
  EXPECT_NEAR(back->tilt_rad, 0.7, 0.5 * std::numbers::pi / 180.0);
  EXPECT_FALSE(parse_crash_text("1001 steps, 0 overruns").has_value());
  EXPECT_FALSE(parse_crash_text("crashed at t = soon").has_value());
  EXPECT_FALSE(parse_crash_text("").has_value());
}

TEST(FlightExitCode, DivergedBeforeCrashedBeforeClean) {
  ControllerSummary clean, crashed, diverged;
  crashed.crashes = 1;
  diverged.all_finite = false;
  EXPECT_EQ(flight_exit_code({clean, clean}), 0);
  EXPECT_EQ(flight_exit_code({clean, crashed}), 4);
  EXPECT_EQ(flight_exit_code({crashed, diverged}), 3);
  EXPECT_EQ(flight_exit_code({}), 0);
}

}  // namespace
}  // namespace tf::sim

namespace tf::sim {
namespace {

// A run stopped early (`trustfly up` after SIGINT) is as fast as the part it flew: the
// factor is the flown time over the wall time, not the whole scenario's (a 60 s real-time
// run stopped after 3.8 s printed "16 x real").
TEST(Summary, RealtimeFactorOfAPartialRunIsOfTheFlownPart) {
  ScenarioSpec spec;
  spec.duration_s = 60.0;
  spec.control_period_s = 0.1;
  RunResult partial = run_with_error(0.5);  // 21 states: steps 0..20, 2 s of the 60
  partial.wall_time_s = 2.0;
  EXPECT_DOUBLE_EQ(summarize(spec, "esn", {partial}).realtime_factor, 1.0);
  spec.duration_s = 2.0;  // the same states are then the whole run
  EXPECT_DOUBLE_EQ(summarize(spec, "esn", {partial}).realtime_factor, 1.0);
  partial.wall_time_s = 0.5;
  EXPECT_DOUBLE_EQ(summarize(spec, "esn", {partial}).realtime_factor, 4.0);
}

}  // namespace
}  // namespace tf::sim
