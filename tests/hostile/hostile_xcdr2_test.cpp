// Truncated big-endian XCDR2 samples against the running stack: Table 5.2 scenario A in
// synchronous lockstep (plant + disturbance + controller(esn, sync) + learner, four
// processes over DDS) while tests/hostile/xcdr2_attacker.cpp publishes, as raw bytes
// under our type names, EsnWeightSnapshot samples whose weight sequence claims n doubles
// in 4n bytes (at the controller) and VehicleState samples cut 4 bytes into their last
// double (at the controller and the learner, during the flight). Unguarded, Cyclone
// 0.10.2's normaliser byte-swaps up to 4n bytes past each reader's receive buffer (the
// controller ended in "double free or corruption"); libs/dds's guard
// (tf/dds/xcdr2_guard.hpp) refuses them before it runs. Asserted: no service died, the
// flight and the snapshot version flown at each step are the embedded run's bit for bit,
// the controller counted the refused samples in ControllerStatus.wire_samples_refused,
// and each reader's log names the refused type once (rate-limited).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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

using namespace std::chrono_literals;
using tf::testing::ChildProcess;
namespace fs = std::filesystem;

using tf::testing::logged_argv;
using tf::testing::read_file;

namespace {

const char* kScenario = "configs/scenarios/thesis-5.6.3.yaml";
constexpr double kDurationS = 12.0;
constexpr int kSnapshots = 40;
constexpr int kStates = 100;
constexpr int kCommands = 50;

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::vector<std::string> service(const std::string& name, std::uint32_t domain,
                                 const std::vector<std::string>& extra) {
  return tf::testing::lockstep_service(name, kScenario, kDurationS, domain, extra);
}

// `readers`: the attacker sends once that many readers matched it.
std::vector<std::string> attacker(std::uint32_t domain, const std::string& shape, int count, int readers,
                                  const std::string& every_s, const std::string& match_timeout_s = "120") {
  return {tf::testing::binary_path("tests/hostile/xcdr2-attacker"), "--domain", std::to_string(domain), "--shape",
          shape, "--count", std::to_string(count), "--readers", std::to_string(readers), "--every-s", every_s,
          "--weights", "4096", "--match-timeout-s", match_timeout_s};
}

constexpr const char* kRefusedLine = "refused an XCDR2 sample of ";

}  // namespace

TEST(HostileXcdr2, TruncatedXcdr2IsRefusedBeforeCycloneAndChangesNothing) {
  const auto domain = tf::testing::test_domain_id(67);
  const fs::path dir = fs::temp_directory_path() / ("tf-hostile-xcdr2-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string trace = (dir / "plant.trace").string();
  std::vector<trustfly_ControllerStatus> rows;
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
    // Before the flight (each attacker waits for its readers' acknowledgements): snapshots
    // at the controller, states at the controller and the learner; more states during it.
    ChildProcess snapshots(
        logged_argv(dir, "attacker-snapshot", "0", attacker(domain, "snapshot", kSnapshots, 1, "0.05")));
    ChildProcess states(logged_argv(dir, "attacker-state", "0", attacker(domain, "state", kStates, 2, "0.02")));
    ASSERT_EQ(snapshots.wait(150s), 0) << read_file(dir / "attacker-snapshot.err");
    ASSERT_EQ(states.wait(150s), 0) << read_file(dir / "attacker-state.err");
    // Commands at the plant (and the learner), from when the plant exists until after the
    // flight has begun.
    ChildProcess commands(logged_argv(dir, "attacker-command", "0", attacker(domain, "command", kCommands, 2, "0.01")));
    ChildProcess in_flight(
        logged_argv(dir, "attacker-in-flight", "0", attacker(domain, "state", 200, 2, "0.01", "20")));
    ChildProcess plant(logged_argv(dir, "plant", "0", service("plant", domain, {"--trace", trace})));
    const auto give_up = std::chrono::steady_clock::now() + 150s;
    while (!plant.wait(0ms) && std::chrono::steady_clock::now() < give_up) {
      statuses.wait(20ms);
      drain();
    }
    // No service died, and the run finished.
    EXPECT_EQ(plant.wait(30s), 0) << read_file(dir / "plant.err");
    EXPECT_EQ(commands.wait(30s), 0) << read_file(dir / "attacker-command.err");
    EXPECT_EQ(controller.wait(30s), 0) << read_file(dir / "controller.err");
    EXPECT_EQ(learner.wait(30s), 0) << read_file(dir / "learner.err");
    EXPECT_EQ(disturbance.wait(30s), 0) << read_file(dir / "disturbance.err");
    // It may find its readers gone before it matched them (a short flight): exit 2.
    const auto in_flight_exit = in_flight.wait(30s);
    EXPECT_TRUE(in_flight_exit == 0 || in_flight_exit == 2) << read_file(dir / "attacker-in-flight.err");
    const auto until = std::chrono::steady_clock::now() + 300ms;
    while (std::chrono::steady_clock::now() < until) {
      statuses.wait(20ms);
      drain();
    }
  }
  const std::string controller_log = read_file(dir / "controller.err");
  const std::string learner_log = read_file(dir / "learner.err");
  const std::string snapshot_attack = read_file(dir / "attacker-snapshot.out");
  EXPECT_NE(snapshot_attack.find("sent " + std::to_string(kSnapshots) + " snapshot samples"), std::string::npos)
      << snapshot_attack;
  const std::string state_attack = read_file(dir / "attacker-state.out");
  EXPECT_NE(state_attack.find("sent " + std::to_string(kStates) + " state samples"), std::string::npos) << state_attack;

  // Refused before Cyclone's deserialiser, named once per type in each reader's log
  // (the rest only counted).
  EXPECT_EQ(occurrences(controller_log, std::string(kRefusedLine) + "trustfly::EsnWeightSnapshot"), 1u)
      << controller_log;
  EXPECT_EQ(occurrences(learner_log, std::string(kRefusedLine) + "trustfly::VehicleState"), 1u) << learner_log;
  const std::string plant_log = read_file(dir / "plant.err");
  EXPECT_EQ(occurrences(plant_log, std::string(kRefusedLine) + "trustfly::ActuatorCommand"), 1u) << plant_log;
  EXPECT_NE(read_file(dir / "attacker-command.out").find("sent " + std::to_string(kCommands) + " command samples"),
            std::string::npos);

  // Counted: every forged snapshot and state reached the controller's readers before the
  // flight and was refused on the wire, as a malformed sample of its topic.
  const auto spec = [] {
    auto s = tf::scenario::load_scenario(tf::testing::source_path(kScenario));
    s.duration_s = kDurationS;
    return s;
  }();
  ASSERT_EQ(rows.size(), spec.step_count() + 1);
  EXPECT_GE(rows.front().wire_samples_refused, static_cast<std::uint32_t>(kSnapshots + kStates));
  EXPECT_GE(rows.back().wire_samples_refused, rows.front().wire_samples_refused);
  EXPECT_NE(std::string(rows.front().last_wire_refusal).find("malformed sample on trustfly/"), std::string::npos)
      << rows.front().last_wire_refusal;

  // The flight, and the snapshot flown at each step, are the embedded run's bit for bit.
  const auto embedded = tf::sim::run_embedded(spec, "esn", spec.seed);
  ASSERT_NO_FATAL_FAILURE(tf::testing::expect_trace_equals_embedded(trace, embedded.rows, spec.step_count()));
  for (std::size_t k = 0; k < rows.size(); ++k)
    ASSERT_EQ(rows[k].snapshot_version_applied, embedded.rows[k].esn_version) << "step " << k;
  fs::remove_all(dir);
}
