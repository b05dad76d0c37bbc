// Table 5.2 scenario A in real time, ESN controller with its learner process, flown once
// clean and once beside snapshot_attacker (a hostile participant of ours on the same
// domain: 2-million-weight snapshots, a second writer republishing each genuine snapshot
// negated with version + 1000 and stamped in the future, stale versions, bursts as fast
// as a local writer goes, forged learner heartbeats, heartbeats with a 10,000-character
// string, an unterminated string and an out-of-range enum). Asserts what the vehicle
// did: no service died, the run finished, the genuine snapshots were still applied and no
// forged one was, the error stayed within 4 x the clean run's and within the nominal
// law's, every bad sample was counted with its reason, and the controller's peak RSS
// (VmHWM) stayed under the 32 MB goal.
// Plant and disturbance on core 0, controller and learner on core 1, the attacker on
// core 0.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <optional>
#include <string>
#include <thread>

#include "../support/child_process.hpp"
#include "../support/keep_all_qos.hpp"
#include "../support/paths.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/esn/snapshot_validation.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/embedded_run.hpp"

using namespace std::chrono_literals;
using tf::testing::ChildProcess;

namespace {

const char* kScenario = "configs/scenarios/thesis-5.6.3.yaml";
constexpr double kDurationS = 10.0;
constexpr double kAttackS = 6.0;  // ends well before the run, so that all of it is counted
constexpr std::uint64_t kControllerRssGoalKiB = 32 * 1024;

std::vector<std::string> service(const std::string& name, const std::string& core, std::uint32_t domain,
                                 std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"/usr/bin/taskset", "-c", core,
                                   tf::testing::binary_path("services/" + name + "/trustfly-" + name), "--scenario",
                                   tf::testing::source_path(kScenario), "--domain", std::to_string(domain),
                                   "--duration", std::to_string(kDurationS), "--mode", "realtime", "--log-level",
                                   "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// VmHWM (peak resident set) of a live process, KiB; 0 if it is gone.
std::uint64_t peak_rss_kib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6));
  }
  return 0;
}

struct FlightResult {
  std::vector<trustfly_ControllerStatus> rows;
  std::uint64_t controller_peak_rss_kib = 0;
  std::array<double, 3> mae_m{};
  std::map<std::string, std::uint64_t> sent;  // the attacker's report
};

std::map<std::string, std::uint64_t> read_report(const std::string& path) {
  std::map<std::string, std::uint64_t> out;
  std::ifstream in(path);
  std::string key;
  std::uint64_t value = 0;
  while (in >> key >> value) out[key] = value;
  return out;
}

// One four-process flight (and the attacker when `attack`); the test's status reader is
// created first so that it sees the statuses from the start.
void fly(std::uint32_t domain, std::uint32_t vehicle_id, bool attack, FlightResult& result) {
  tf::dds::Participant participant({domain, {}});
  tf::dds::Reader<trustfly_ControllerStatus> statuses(participant, tf::dds::topic_spec("controller_status"),
                                                      tf::testing::keep_all_no_deadline());
  const std::string report =
      (std::filesystem::temp_directory_path() / ("tf-attacker-" + std::to_string(::getpid()) + ".txt")).string();
  ChildProcess learner(service("learner", "1", domain));
  ChildProcess controller(service("controller", "1", domain, {"--controller", "esn"}));
  ChildProcess disturbance(service("disturbance", "0", domain));
  std::optional<ChildProcess> attacker;
  if (attack) {
    attacker.emplace(std::vector<std::string>{"/usr/bin/taskset", "-c", "0",
                                              tf::testing::binary_path("tests/hostile/snapshot_attacker"), "--domain",
                                              std::to_string(domain), "--vehicle-id",
                                              std::to_string(vehicle_id), "--attack-s", std::to_string(kAttackS),
                                              "--report", report});
  }
  ChildProcess plant(service("plant", "0", domain));
  auto drain = [&] {
    statuses.take_each([&](const trustfly_ControllerStatus& s, const dds_sample_info_t&) { result.rows.push_back(s); });
    result.controller_peak_rss_kib = std::max(result.controller_peak_rss_kib, peak_rss_kib(controller.pid()));
  };
  const auto give_up = std::chrono::steady_clock::now() + 90s;
  while (!plant.wait(0ms) && std::chrono::steady_clock::now() < give_up) {
    statuses.wait(20ms);
    drain();
  }
  // No service died, and the run finished.
  ASSERT_EQ(plant.wait(30s), 0);
  // The controller's last breath: its peak is final once it has answered the last state.
  while (!controller.wait(0ms)) {
    drain();
    std::this_thread::sleep_for(10ms);
    if (std::chrono::steady_clock::now() > give_up + 30s) break;
  }
  ASSERT_EQ(controller.wait(30s), 0);
  ASSERT_EQ(learner.wait(30s), 0);
  ASSERT_EQ(disturbance.wait(30s), 0);
  if (attacker) {
    ASSERT_EQ(attacker->wait(30s), 0);
    result.sent = read_report(report);
    std::filesystem::remove(report);
  }
  drain();
  ASSERT_FALSE(result.rows.empty());
  for (const auto& s : result.rows)
    for (std::size_t i = 0; i < 3; ++i) result.mae_m[i] += std::abs(s.position_error_ned_m[i]);
  for (auto& v : result.mae_m) v /= static_cast<double>(result.rows.size());
}

}  // namespace

TEST(HostileSnapshots, TheAttackedFlightKeepsItsLearnerAndCountsEveryBadSample) {
  auto spec = tf::scenario::load_scenario(tf::testing::source_path(kScenario));
  spec.duration_s = kDurationS;
  const auto nominal = tf::sim::run_embedded(spec, "nominal", spec.seed).metrics.mae_m;

  FlightResult clean, attacked;
  ASSERT_NO_FATAL_FAILURE(fly(tf::testing::test_domain_id(61), spec.vehicle_id, false, clean));
  ASSERT_NO_FATAL_FAILURE(fly(tf::testing::test_domain_id(62), spec.vehicle_id, true, attacked));
  const auto& sent = attacked.sent;
  const auto& last = attacked.rows.back();
  std::printf("clean:    MAE [%.4f, %.4f, %.4f] m, controller VmHWM %llu KiB, %u snapshots applied\n", clean.mae_m[0],
              clean.mae_m[1], clean.mae_m[2], static_cast<unsigned long long>(clean.controller_peak_rss_kib),
              clean.rows.back().snapshots_applied);
  std::printf("attacked: MAE [%.4f, %.4f, %.4f] m, controller VmHWM %llu KiB, %u snapshots applied, %u rejected, "
              "%u foreign, %u learner claims, %u refused on the wire (last: %s)\n",
              attacked.mae_m[0], attacked.mae_m[1], attacked.mae_m[2],
              static_cast<unsigned long long>(attacked.controller_peak_rss_kib), last.snapshots_applied,
              last.snapshots_rejected, last.snapshots_foreign, last.learner_claims_foreign, last.wire_samples_refused,
              last.last_wire_refusal);
  for (const auto& [k, v] : sent) std::printf("  attacker sent %s: %llu\n", k.c_str(), static_cast<unsigned long long>(v));

  // The attack happened: genuine snapshots were seen and answered.
  ASSERT_GT(sent.at("genuine_seen"), 10u);
  ASSERT_GT(sent.at("oversize"), 0u);
  ASSERT_GT(sent.at("burst_snapshots"), 0u);

  // Every bad sample counted with its reason: the foreign writer's snapshots (negated,
  // stale, bursts) as foreign, none applied; the 2-million-weight ones and the malformed
  // heartbeats refused on the wire; the forged learner heartbeats as foreign claims.
  EXPECT_EQ(last.snapshots_foreign, sent.at("negated") + sent.at("stale") + sent.at("burst_snapshots"));
  EXPECT_EQ(last.wire_samples_refused, sent.at("oversize") + sent.at("huge") + sent.at("open") + sent.at("enum"));
  EXPECT_NE(std::string(last.last_wire_refusal), "");
  EXPECT_EQ(last.learner_claims_foreign, sent.at("claim"));
  // No forged version was ever in use (the forger's start at the genuine version + 1000).
  std::uint64_t newest_genuine = 0;
  for (const auto& s : clean.rows) newest_genuine = std::max(newest_genuine, s.snapshot_version_applied);
  for (const auto& s : attacked.rows) {
    ASSERT_LT(s.snapshot_version_applied, newest_genuine + 500) << "step " << s.step;
  }
  // Refusals of the learner's own snapshots, if any, only for age (as in learner_test).
  if (last.snapshots_rejected > 0) {
    EXPECT_STREQ(last.last_reject_reason, tf::esn::to_string(tf::esn::SnapshotDecision::kStale));
  }

  // The genuine learner's snapshots were still applied: most steps compensated, as clean.
  std::size_t compensated = 0;
  for (const auto& s : attacked.rows) compensated += s.snapshot_version_applied > 0 ? 1u : 0u;
  EXPECT_GT(compensated, attacked.rows.size() * 8 / 10);
  // The error. The flood is not free: every participant's receive path handles the
  // bursts (tens of thousands of samples per second) beside the flight, so the learner's
  // weights arrive later and fewer steps are compensated, more so on a loaded machine.
  // What the attack must not do is what issue 16 found, make
  // learning worse than no learning: the attacked flight stays within the nominal law's
  // error (+10 %) and within 4 x the clean run's on the horizontal axes.
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LE(attacked.mae_m[i], 4.0 * clean.mae_m[i]) << "axis " << i;
    EXPECT_LE(attacked.mae_m[i], 1.1 * nominal[i]) << "axis " << i;
  }
  // Memory: the 16 MB snapshots never reached the controller's heap.
  EXPECT_GT(attacked.controller_peak_rss_kib, 0u);
  EXPECT_LT(attacked.controller_peak_rss_kib, kControllerRssGoalKiB);
}
