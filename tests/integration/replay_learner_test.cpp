// Issue #7: replaying the recorded states and commands into a fresh learner reproduces
// the recorded weight snapshots bit for bit. A lockstep ESN run (plant, disturbance,
// controller with the synchronous learner link, learner) is recorded; its measured
// states and commands are replayed with --fast, paced by the fresh learner's residual
// (--pace-topic, one step in flight: the learner pairs each state with the previous
// command and must not be flooded), and a second logger records what that learner
// publishes. Every snapshot and residual must equal the recorded one, except the
// wall-clock fields (source_wall_time_ns; a snapshot's train_time_s).
// Built only where the learner service exists (tests/integration/CMakeLists.txt).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <map>

#include "logger_harness.hpp"
#include "recorded_messages.hpp"

using namespace std::chrono_literals;
using tf::testing::binary_path;
using tf::testing::ChildProcess;
using tf::testing::logger_command;
using tf::testing::read_by_topic;
using tf::testing::source_path;
using tf::testing::temp_path;

namespace {

std::vector<std::string> service(const std::string& name, const std::string& core, std::uint32_t domain,
                                 std::vector<std::string> extra = {}) {
  extra.insert(extra.begin(), {"--mode", "lockstep"});
  return tf::testing::service_command(name, core, source_path("configs/scenarios/thesis-5.6.3.yaml"), domain, "2.0",
                                      std::move(extra));
}

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Equal bytes outside [4 + 24, 4 + 32) (source_wall_time_ns after the encapsulation
/// header) and the last `wall_tail` bytes.
bool same_except_wall_clock(const std::vector<std::byte>& a, const std::vector<std::byte>& b, std::size_t wall_tail) {
  if (a.size() != b.size() || a.size() < 36 + wall_tail) return false;
  for (std::size_t k = 0; k + wall_tail < a.size(); ++k)
    if ((k < 28 || k >= 36) && a[k] != b[k]) return false;
  return true;
}

}  // namespace

TEST(ReplayLearner, RecordedStatesAndCommandsReproduceTheWeightSnapshots) {
  const auto recorded = temp_path("learner-recorded.mcap");
  const auto replayed = temp_path("learner-replayed.mcap");
  {
    const auto domain = tf::testing::test_domain_id(41);
    tf::dds::Participant watcher({domain, {}});
    ASSERT_NO_FATAL_FAILURE(tf::testing::record_lockstep_run(
        watcher, {logger_command(recorded, domain, {"--mode", "lockstep"}),
                  service("controller", "1", domain, {"--controller", "esn", "--learner", "sync"}),
                  service("disturbance", "0", domain), service("plant", "0", domain),
                  service("learner", "1", domain)}));
  }
  {
    const auto domain = tf::testing::test_domain_id(42);
    tf::dds::Participant watcher({domain, {}});
    ChildProcess logger(logger_command(replayed, domain,
                                       {"--stop-on", "", "--include", "trustfly/learner/.*", "--mode", "lockstep"}));
    ChildProcess learner(service("learner", "1", domain));
    ASSERT_TRUE(tf::testing::wait_for_services(watcher, {"logger"}, trustfly_SERVICE_STATE_RUNNING, 60s));
    ASSERT_EQ(run(binary_path("services/trustfly/trustfly") + " --log-level warn replay " + recorded.string() +
                  " --domain " + std::to_string(domain) +
                  " --fast --topics 'trustfly/(state/measured|actuator/command)'"
                  " --pace-topic trustfly/learner/residual --pace-lag 1 --wait-timeout 60"),
              0);
    ASSERT_EQ(learner.wait(60s), 0) << "the fresh learner did not finish on the replayed run";
    ::kill(logger.pid(), SIGTERM);
    ASSERT_EQ(logger.wait(30s), 0);
  }
  const auto want = read_by_topic(recorded), got = read_by_topic(replayed);
  for (const auto& [topic, wall_tail] : std::map<std::string, std::size_t>{
           {"trustfly/learner/esn_weights", 8},  // train_time_s, the snapshot's last field
           {"trustfly/learner/residual", 0}}) {
    ASSERT_TRUE(want.count(topic) && got.count(topic)) << topic;
    const auto& a = want.at(topic);
    const auto& b = got.at(topic);
    EXPECT_GT(a.size(), 10u) << topic;
    ASSERT_EQ(b.size(), a.size()) << topic;
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_TRUE(same_except_wall_clock(a[i].cdr, b[i].cdr, wall_tail)) << topic << " message " << i;
  }
  std::filesystem::remove(recorded);
  std::filesystem::remove(replayed);
}
