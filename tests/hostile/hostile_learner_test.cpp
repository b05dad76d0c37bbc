// A hostile participant against the learner: Table 5.2 scenario A in synchronous lockstep
// (plant + disturbance + controller(esn, sync) + learner, four processes over DDS) while
// tests/hostile/state_attacker.cpp publishes forged measured states and commands (NaN,
// Inf, 1e300, 10^6 m away, no rotation, rotors beyond their limit, another vehicle,
// replayed and out-of-order steps, the time of another step, steps past the end and far
// ahead, a sample stamped an hour ahead, stale and future commands) and residual reports
// as if from the learner (announcing a snapshot version that never comes), in bursts from
// 1 s to 10 s of the 12 s flight, while holding a snapshot writer of its own.
// Synchronous lockstep makes the run deterministic, so the assertion is exact: every
// forged sample is refused by the learner (and every forged state by the controller),
// counted under the reason the attacker aimed at, every forged report is counted as
// foreign by the controller, and the flight, the learner's snapshots and the version the
// controller flew at each step are the embedded run's bit for bit, as without the
// attacker (learner_test). A second flight SIGKILLs the learner half way while the
// attacker's snapshot writer is alive: the synchronous controller flies on with the base
// law (the learner's liveliness is its own, not any snapshot writer's) and the run ends.
// Plant and disturbance on core 0, controller and learner on core 1, the attacker on 0.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "../integration/exact_trace.hpp"
#include "../support/child_process.hpp"
#include "../support/keep_all_qos.hpp"
#include "../support/logged_process.hpp"
#include "../support/paths.hpp"
#include "../support/scratch_dir.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/bridge/received_inputs.hpp"

using namespace std::chrono_literals;
using tf::testing::ChildProcess;
namespace fs = std::filesystem;

using tf::testing::logged_argv;
using tf::testing::read_file;

namespace {

const char* kScenario = "configs/scenarios/thesis-5.6.3.yaml";
constexpr double kDurationS = 12.0;

std::vector<std::string> service(const std::string& name, std::uint32_t domain,
                                 const std::vector<std::string>& extra) {
  return tf::testing::lockstep_service(name, kScenario, kDurationS, domain, extra);
}

// "states 12 (not finite 4, out of order 8)": how bridge::ReceivedInputs::describe reports
// these counts (reason number -> samples).
std::string described(const char* what, const std::map<std::size_t, std::uint64_t>& counts) {
  std::uint64_t total = 0;
  std::string reasons;
  for (const auto& [reason, n] : counts) {
    total += n;
    reasons += (reasons.empty() ? "" : ", ") + std::string(tf::bridge::to_string(static_cast<tf::bridge::InputReject>(reason))) +
               " " + std::to_string(n);
  }
  return std::string(what) + " " + std::to_string(total) + " (" + reasons + ")";
}

struct Flight {
  std::vector<trustfly_ControllerStatus> rows;
  std::string learner_log, attacker_out;
  int learner_exit = -1;
};

// One synchronous lockstep flight beside the attacker (its extra arguments); with
// `kill_at_step`, the learner is SIGKILLed once the controller has answered that step.
Flight fly(const fs::path& dir, std::uint32_t domain, const std::string& trace,
           const std::vector<std::string>& attacker_args, std::optional<std::uint64_t> kill_at_step = {}) {
  Flight flight;
  auto& rows = flight.rows;
  {
    tf::dds::Participant participant({domain, {}});
    auto qos = tf::testing::keep_all_no_deadline();
    qos.late_joiner_depth = 64;  // the status writer's late-joiner history: a fast run outruns discovery
    tf::dds::Reader<trustfly_ControllerStatus> statuses(participant, tf::dds::topic_spec("controller_status"), qos);
    auto drain = [&] {
      statuses.take_each([&](const trustfly_ControllerStatus& s, const dds_sample_info_t&) { rows.push_back(s); });
    };
    ChildProcess learner(logged_argv(dir, "learner", "1", service("learner", domain, {"--log-level", "info"})));
    ChildProcess controller(logged_argv(dir, "controller", "1",
                                   service("controller", domain, {"--controller", "esn", "--learner", "sync"})));
    ChildProcess disturbance(logged_argv(dir, "disturbance", "0", service("disturbance", domain, {})));
    std::vector<std::string> attacker_argv{tf::testing::binary_path("tests/hostile/state-attacker"),
                                           "--domain",
                                           std::to_string(domain),
                                           "--scenario",
                                           tf::testing::source_path(kScenario),
                                           "--duration",
                                           std::to_string(kDurationS),
                                           "--timeout-s",
                                           "150"};
    attacker_argv.insert(attacker_argv.end(), attacker_args.begin(), attacker_args.end());
    ChildProcess attacker(logged_argv(dir, "attacker", "0", attacker_argv));
    std::vector<std::string> plant_args;
    if (!trace.empty()) plant_args = {"--trace", trace};
    ChildProcess plant(logged_argv(dir, "plant", "0", service("plant", domain, plant_args)));
    const auto give_up = std::chrono::steady_clock::now() + 150s;
    while (!plant.wait(0ms) && std::chrono::steady_clock::now() < give_up) {
      statuses.wait(20ms);
      drain();
      if (kill_at_step && !rows.empty() && rows.back().step >= *kill_at_step && !learner.wait(0ms)) {
        ::kill(learner.pid(), SIGKILL);
        kill_at_step.reset();
      }
    }
    // No service died (but the one we killed), and the run finished.
    EXPECT_EQ(plant.wait(30s), 0) << read_file(dir / "plant.err");
    EXPECT_EQ(controller.wait(30s), 0) << read_file(dir / "controller.err");
    flight.learner_exit = learner.wait(30s).value_or(-1);
    EXPECT_EQ(disturbance.wait(30s), 0) << read_file(dir / "disturbance.err");
    EXPECT_EQ(attacker.wait(30s), 0) << read_file(dir / "attacker.err");
    const auto until = std::chrono::steady_clock::now() + 300ms;
    while (std::chrono::steady_clock::now() < until) {
      statuses.wait(20ms);
      drain();
    }
  }
  flight.learner_log = read_file(dir / "learner.err");
  flight.attacker_out = read_file(dir / "attacker.out");
  return flight;
}

tf::sim::ScenarioSpec scenario() {
  auto s = tf::scenario::load_scenario(tf::testing::source_path(kScenario));
  s.duration_s = kDurationS;
  return s;
}

TEST(HostileLearner, ForgedStatesAndCommandsAreRefusedCountedAndChangeNothing) {
  const auto domain = tf::testing::test_domain_id(64);
  const fs::path dir = fs::temp_directory_path() / ("tf-hostile-learner-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string trace = (dir / "plant.trace").string();
  const Flight flight = fly(dir, domain, trace,
                            {"--start-s", "1", "--stop-s", "10", "--every-s", "0.5", "--burst", "2", "--reports",
                             "--foreign-snapshot-writer"});
  EXPECT_EQ(flight.learner_exit, 0) << flight.learner_log;
  const auto& rows = flight.rows;
  const std::string& learner_log = flight.learner_log;
  const std::string& attacker_out = flight.attacker_out;
  std::map<std::size_t, std::uint64_t> states, commands;
  std::uint64_t reports = 0;
  {
    std::istringstream in(attacker_out);
    std::string topic;
    std::size_t reason = 0;
    std::uint64_t n = 0;
    while (in >> topic >> reason >> n) {
      if (topic == "state") states[reason] = n;
      if (topic == "command") commands[reason] = n;
      if (topic == "report") reports = n;
    }
  }
  // Every reason the attacker aims at was provoked.
  using R = tf::bridge::InputReject;
  for (const R r : {R::kWrongVehicle, R::kNotFinite, R::kOutOfRange, R::kStepTime, R::kOutOfOrder, R::kStepJump}) {
    EXPECT_TRUE(states.contains(static_cast<std::size_t>(r))) << tf::bridge::to_string(r) << "\n" << attacker_out;
    EXPECT_TRUE(commands.contains(static_cast<std::size_t>(r))) << tf::bridge::to_string(r) << "\n" << attacker_out;
  }

  // Another vehicle's samples never reach the checks: the services serve one vehicle and
  // DDS drops the others before the reader's history (libs/dds vehicle scope; counted
  // there, dds_vehicle_scope_test and fleet_isolation_test). The learner refused every
  // other forged sample under its reason, and nothing else.
  auto checked = [](std::map<std::size_t, std::uint64_t> counts) {
    counts.erase(static_cast<std::size_t>(R::kWrongVehicle));
    return counts;
  };
  const auto checked_states = checked(states), checked_commands = checked(commands);
  const std::string expected =
      "refused " + described("states", checked_states) + ", " + described("commands", checked_commands);
  const auto last_line = learner_log.rfind("learned from");
  ASSERT_NE(last_line, std::string::npos) << learner_log;
  EXPECT_NE(learner_log.find(expected, last_line), std::string::npos)
      << "expected '" << expected << "' in\n" << learner_log.substr(last_line);

  // The controller refused every forged state, never a genuine one, and took no forged
  // report.
  const auto spec = scenario();
  ASSERT_EQ(rows.size(), spec.step_count() + 1);
  std::uint64_t forged_states = 0;
  for (const auto& [reason, n] : checked_states) forged_states += n;
  EXPECT_EQ(rows.back().states_rejected, forged_states);
  EXPECT_EQ(rows.back().snapshots_rejected, 0u);
  EXPECT_GT(reports, 0u) << attacker_out;
  EXPECT_EQ(rows.back().reports_foreign, reports);

  // The flight, and the snapshot flown at each step, are the embedded run's bit for bit.
  const auto embedded = tf::sim::run_embedded(spec, "esn", spec.seed);
  ASSERT_NO_FATAL_FAILURE(tf::testing::expect_trace_equals_embedded(trace, embedded.rows, spec.step_count()));
  for (std::size_t k = 0; k < rows.size(); ++k)
    ASSERT_EQ(rows[k].snapshot_version_applied, embedded.rows[k].esn_version) << "step " << k;
  std::printf("forged: %s; %s; reports %llu\n", described("states", states).c_str(),
              described("commands", commands).c_str(), static_cast<unsigned long long>(reports));
  fs::remove_all(dir);
}

TEST(HostileLearner, ADeadLearnerIsLostThoughAForeignSnapshotWriterLives) {
  const auto domain = tf::testing::test_domain_id(65);
  const fs::path dir = fs::temp_directory_path() / ("tf-hostile-learner-kill-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto spec = scenario();
  const std::uint64_t kill_at = spec.step_count() / 2;
  // No attack rounds: only the attacker's snapshot writer (alive, never writing).
  const Flight flight = fly(dir, domain, "", {"--start-s", "1e9", "--foreign-snapshot-writer"}, kill_at);
  EXPECT_NE(flight.learner_exit, 0) << "the learner was killed";
  const auto& rows = flight.rows;
  ASSERT_EQ(rows.size(), spec.step_count() + 1) << "every step was answered";
  std::size_t compensated_before = 0, compensated_at_end = 0;
  for (const auto& s : rows) {
    if (s.step < kill_at) compensated_before += s.snapshot_version_applied > 0 ? 1u : 0u;
    if (s.step + 10 > spec.step_count()) compensated_at_end += s.snapshot_version_applied > 0 ? 1u : 0u;
  }
  EXPECT_GT(compensated_before, kill_at / 2);
  EXPECT_EQ(compensated_at_end, 0u) << "the controller kept waiting for or flying the dead learner";
  fs::remove_all(dir);
}

}  // namespace
