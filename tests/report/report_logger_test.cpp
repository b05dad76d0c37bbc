// `trustfly report` on a trustfly-logger recording of a distributed lockstep run (three
// service processes over DDS on loopback): no scenario metadata and no reference topic,
// so the reference comes from the controller status (p_measured - e_p); the metrics
// must still equal `trustfly sim` of the same scenario, seed and duration (the
// distributed run reproduces the embedded one bit for bit), and the ESN plots are
// skipped with a note.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "../integration/logger_harness.hpp"

using namespace std::chrono_literals;
using tf::testing::binary_path;
using tf::testing::ChildProcess;
using tf::testing::source_path;

namespace {

std::vector<std::string> service(const std::string& name, const std::string& core, const std::string& scenario,
                                 std::uint32_t domain, const std::string& duration) {
  return {"/usr/bin/taskset", "-c", core, binary_path("services/" + name + "/trustfly-" + name), "--scenario", scenario,
          "--domain", std::to_string(domain), "--duration", duration, "--log-level", "warn"};
}

std::pair<int, std::string> run_command(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, out};
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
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
  ChildProcess logger(tf::testing::logger_command(file, domain));
  ChildProcess controller(service("controller", "1", scenario, domain, duration));
  ChildProcess disturbance(service("disturbance", "0", scenario, domain, duration));
  ASSERT_TRUE(tf::testing::wait_for_services(watcher, {"controller", "disturbance"}, trustfly_SERVICE_STATE_READY, 60s));
  ASSERT_TRUE(tf::testing::wait_for_services(watcher, {"logger"}, trustfly_SERVICE_STATE_RUNNING, 60s));
  ChildProcess plant(service("plant", "0", scenario, domain, duration));
  ASSERT_EQ(plant.wait(120s), 0);
  ASSERT_EQ(controller.wait(30s), 0);
  ASSERT_EQ(disturbance.wait(30s), 0);
  ASSERT_EQ(logger.wait(30s), 0);

  const std::string tf_cli = binary_path("services/trustfly/trustfly") + " --log-level warn ";
  const auto sim = run_command(tf_cli + "sim " + scenario + " --seeds 1 --duration " + duration + " --json");
  ASSERT_EQ(sim.first, 0) << sim.second;
  const auto report = run_command(tf_cli + "report " + file.string() + " --json --out " + out.string());
  ASSERT_EQ(report.first, 0) << report.second;
  EXPECT_EQ(metric_fields(report.second), metric_fields(sim.second));

  std::ifstream in(out / "index.html");
  std::stringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find("reference = measured position - controller position error"), std::string::npos);
  EXPECT_NE(html.str().find("ESN prediction against label (Fig. 5.4)</b>: no trustfly/learner/residual"),
            std::string::npos);
  for (const char* png : {"trajectory_2d.png", "position_error.png", "control.png", "estimates.png", "disturbance.png"})
    EXPECT_TRUE(std::filesystem::exists(out / png)) << png;
  std::filesystem::remove_all(out);
  std::filesystem::remove(file);
}
