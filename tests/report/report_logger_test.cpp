// `trustfly report` on a trustfly-logger recording of a distributed lockstep run (three
// service processes over DDS on loopback): no scenario metadata and no reference topic,
// so the reference comes from the controller status (p_measured - e_p); the metrics
// must still equal `trustfly sim` of the same scenario, seed and duration (the
// distributed run reproduces the embedded one bit for bit), and the ESN plots are
// skipped with a note.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "../integration/logger_harness.hpp"
#include "cli_support.hpp"

using namespace std::chrono_literals;
using tf::testing::binary_path;
using tf::testing::service_command;
using tf::testing::Csv;
using tf::testing::read_csv;
using tf::testing::run_command;
using tf::testing::source_path;

namespace {

/// The first three numbers after `key` in a JSON text.
std::vector<double> numbers_after(const std::string& json, const std::string& key) {
  std::vector<double> out;
  const auto at = json.find(key);
  if (at == std::string::npos) return out;
  const char* p = json.c_str() + at + key.size();
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    out.push_back(std::strtod(p, &end));
    if (end == p) return {};
    p = end;
    while (*p == ',' || *p == ' ') ++p;
  }
  return out;
}

std::string metric_fields(const std::string& json) {
  const auto from = json.find("\"mae_m\"");
  const auto to = json.find("\"wall_s\"");
  if (from == std::string::npos || to == std::string::npos) return "<no metrics in: " + json + ">";
  return json.substr(from, to - from);
}

}  // namespace

TEST(ReportOfLoggerFile, DistributedRunGivesTheEmbeddedMetrics) {
  const std::string scenario = source_path("configs/scenarios/thesis-5.6.3.yaml");
  const std::string duration = "2";
  const auto domain = tf::testing::test_domain_id(47);
  const auto file = tf::testing::temp_path("report-dist.mcap");
  const auto out = tf::testing::temp_path("report-dist");
  tf::dds::Participant watcher({domain, {}});
  ASSERT_NO_FATAL_FAILURE(tf::testing::record_lockstep_run(
      watcher, {tf::testing::logger_command(file, domain),
                service_command("controller", "1", scenario, domain, duration),
                service_command("disturbance", "0", scenario, domain, duration),
                service_command("plant", "0", scenario, domain, duration, {"--wait-for-recorders", "logger"})}));

  const std::string tf_cli = binary_path("services/trustfly/trustfly") + " --log-level warn ";
  const auto embedded_dir = tf::testing::temp_path("report-embedded");
  const auto sim = run_command(tf_cli + "sim " + scenario + " --seeds 1 --duration " + duration + " --json --out " +
                               embedded_dir.string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const auto report = run_command(tf_cli + "report " + file.string() + " --json --out " + out.string());
  ASSERT_EQ(report.exit_code, 0) << report.output;

  // The plant waited for the logger to read both state topics (--wait-for-recorders):
  // every state is in the recording. (Without it a lockstep run can outrun the 64-state
  // late-joiner history under load, and states go missing.)
  const Csv embedded = read_csv(embedded_dir / "nominal_seed1.csv");
  const Csv logged = read_csv(out / "trajectory.csv");
  ASSERT_EQ(embedded.rows.size(), 101u);
  ASSERT_EQ(logged.rows.size(), embedded.rows.size()) << "the logger missed states";
  std::array<double, 3> abs_sum{};
  for (std::size_t i = 0; i < logged.rows.size(); ++i) {
    const auto k = static_cast<std::size_t>(logged.at(i, "step"));
    ASSERT_LT(k, embedded.rows.size());
    EXPECT_EQ(logged.at(i, "time_s"), embedded.at(k, "time_s"));
    EXPECT_EQ(logged.at(i, "p_n_m"), embedded.at(k, "p_n_m"));  // bit-identical lockstep
    // Reference rebuilt as p_measured - e_p: equal to rounding.
    const char* axes[] = {"err_n_m", "err_e_m", "err_d_m"};
    for (std::size_t a = 0; a < 3; ++a) {
      EXPECT_NEAR(logged.at(i, axes[a]), embedded.at(k, axes[a]), 1e-12) << "step " << k;
      abs_sum[a] += std::abs(embedded.at(k, axes[a]));
    }
  }
  const auto mae = numbers_after(report.output, "\"mae_m\": [");
  ASSERT_EQ(mae.size(), 3u) << report.output;
  for (std::size_t a = 0; a < 3; ++a)
    EXPECT_NEAR(mae[a], abs_sum[a] / static_cast<double>(logged.rows.size()), 1e-8 * mae[a]) << "axis " << a;
  if (logged.rows.size() == embedded.rows.size()) {
    EXPECT_EQ(metric_fields(report.output), metric_fields(sim.output));
  }
  std::filesystem::remove_all(embedded_dir);

  std::ifstream in(out / "index.html");
  std::stringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find("reference = measured position - controller position error"), std::string::npos);
  const bool complete = html.str().find("incomplete log: first step") == std::string::npos;
  EXPECT_EQ(complete, logged.rows.size() == embedded.rows.size()) << "the page must say when steps are missing";
  EXPECT_NE(html.str().find("ESN prediction against label (Fig. 5.4)</b>: no trustfly/learner/residual"),
            std::string::npos);
  for (const char* png : {"trajectory_2d.png", "position_error.png", "control.png", "estimates.png", "disturbance.png"})
    EXPECT_TRUE(std::filesystem::exists(out / png)) << png;
  std::filesystem::remove_all(out);
  std::filesystem::remove(file);
}
