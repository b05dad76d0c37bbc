// One learner process serving a fleet (issue 18, docs/fleets.md): `learners: shared`
// starts trustfly-learner once with --vehicles, each vehicle with its own ESN, snapshot
// stream and heartbeat. Synchronous lockstep keeps it deterministic: each controller still
// waits for its own vehicle's report of step k-1 before command k, so every vehicle flies
// its `trustfly sim --fleet` run bit for bit, compensation included. The cost of sharing:
// when that one process dies, every vehicle it served falls back to its base law (the
// second test SIGKILLs it once both vehicles flew 150 steps with its readouts; both flights end on the base law,
// neither crashes).
#include <gtest/gtest.h>
#include <signal.h>

#include <map>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "../support/child_process.hpp"
#include "../support/logged_process.hpp"
#include "../support/keep_all_qos.hpp"
#include "../support/paths.hpp"
#include "../support/scratch_dir.hpp"
#include "tf/dds/endpoint.hpp"

using namespace std::chrono_literals;
using tf::testing::ChildProcess;
using tf::testing::read_file;
using tf::testing::Scratch;

namespace {

std::string trustfly() { return tf::testing::binary_path("services/trustfly/trustfly"); }

// Runs `argv` with stdout and stderr into <dir>/<tag>.out and .err; returns its exit code.
std::optional<int> run(const std::vector<std::string>& argv, const Scratch& s, const std::string& tag) {
  return tf::testing::run_logged(s.dir, tag, argv, 240s);
}

// Two vehicles of Table 5.2 A on different seeds, the ESN controller waiting for the learner.
std::string manifest_text(const std::string& learners) {
  return "domain: 1\n"
         "scenario: " +
         tf::testing::source_path("configs/scenarios/thesis-5.6.3.yaml") +
         "\n"
         "vehicles:\n"
         "  - id: 1\n"
         "  - id: 2\n"
         "    offset_ned_m: [0, 5, 0]\n"
         "    seed: 2\n"
         "learners: " +
         learners +
         "\n"
         "services:\n"
         "  controller: {executable: trustfly-controller, args: [--controller, esn, --learner, sync], cpu: [1]}\n"
         "  disturbance: {executable: trustfly-disturbance, cpu: [0]}\n"
         "  plant: {executable: trustfly-plant, cpu: [0], after: [disturbance]}\n"
         "  learner: {executable: trustfly-learner, cpu: [1], args: [--log-level, info]}\n";
}

}  // namespace

TEST(FleetSharedLearner, OneLearnerProcessServesTwoVehiclesEachFliesItsEmbeddedRunBitForBit) {
  const Scratch s("fleet-shared-learner");
  const std::string domain = std::to_string(tf::testing::test_domain_id(44));
  const auto manifest = s.write("fleet.yaml", manifest_text("shared"));
  const std::string duration = "4";
  ASSERT_EQ(run({trustfly(), "up", manifest.string(), "--domain", domain, "--duration", duration, "--json", "--run-dir",
                 (s.dir / "run").string(), "--log-dir", (s.dir / "logs").string()},
                s, "up"),
            0)
      << read_file(s.dir / "up.err");
  const std::string up_text = read_file(s.dir / "up.out");
  const auto up = nlohmann::json::parse(up_text);
  EXPECT_EQ(up.at("result"), "finished") << up_text;
  std::vector<std::string> names;
  for (const auto& service : up.at("services")) {
    names.push_back(service.at("name"));
    EXPECT_EQ(service.at("exit"), "exited with code 0") << service;
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"controller-v1", "controller-v2", "disturbance-v1", "disturbance-v2",
                                             "learner", "plant-v1", "plant-v2"}));
  // Its heartbeats (one per vehicle, which that vehicle's controller adopts) say what it
  // serves; each vehicle's readers refused the other vehicle's samples in the filter.
  for (const auto& service : up.at("services")) {
    if (service.at("name") != "learner") continue;
    const std::string detail = service.at("last_heartbeat_detail");
    EXPECT_TRUE(std::regex_search(
        detail, std::regex(R"(^scenario ended; vehicle [12] of 1,2; \d+ samples of other vehicles dropped)")))
        << detail;
  }
  // One process, a learner per vehicle inside it (its own reservoir seed: learner_seed(run seed)).
  const std::string learner_log = read_file(s.dir / "logs" / "learner.log");
  EXPECT_NE(learner_log.find("vehicle 1: scenario"), std::string::npos) << learner_log;
  EXPECT_NE(learner_log.find("vehicle 2: scenario"), std::string::npos) << learner_log;
  EXPECT_NE(learner_log.find("vehicle 2: learned from 201 states"), std::string::npos) << learner_log;

  ASSERT_EQ(run({trustfly(), "sim", "--fleet", manifest.string(), "--duration", duration, "--json"}, s, "sim"), 0)
      << read_file(s.dir / "sim.err");
  const std::string sim_text = read_file(s.dir / "sim.out");
  const auto sim = nlohmann::json::parse(sim_text);
  ASSERT_EQ(up.at("vehicles").size(), 2u) << up_text;
  ASSERT_EQ(sim.at("vehicles").size(), 2u) << sim_text;
  for (std::size_t v = 0; v < 2; ++v) {
    const auto& mine = up.at("vehicles").at(v);
    const auto& embedded = sim.at("vehicles").at(v);
    for (const std::string key : {"vehicle_id", "controller", "seed", "offset_ned_m"})
      EXPECT_EQ(mine.at(key), embedded.at(key)) << "vehicle " << v + 1 << ": " << key;
    // Bit for bit (JSON numbers print every digit of the double).
    for (const std::string key : {"mae_m", "rmse_m", "max_error_m", "final_error_m", "steps", "all_finite"})
      EXPECT_EQ(mine.at("summary").at(key), embedded.at("summary").at(key)) << "vehicle " << v + 1 << ": " << key;
    EXPECT_EQ(mine.at("states"), 201) << mine;
    const auto& faults = mine.at("faults");
    EXPECT_GT(faults.at("snapshots_applied"), 100) << "vehicle " << v + 1 << " flew with its learner's readouts";
    for (const std::string key :
         {"snapshots_refused", "snapshots_foreign", "reports_foreign", "learner_claims_foreign", "fallbacks_seen"})
      EXPECT_EQ(faults.at(key), 0) << "vehicle " << v + 1 << ": " << key;
  }
  // The two vehicles fly different numbers (seeds, offsets): a learner that mixed their
  // samples or readouts would have shown above.
  EXPECT_NE(up.at("vehicles").at(0).at("summary").at("rmse_m"), up.at("vehicles").at(1).at("summary").at("rmse_m"));
  EXPECT_EQ(up.at("fleet"), sim.at("fleet")) << up_text;
}

TEST(FleetSharedLearner, WhenTheSharedLearnerDiesEveryVehicleItServedFliesOnWithItsBaseLaw) {
  const Scratch s("fleet-shared-learner-kill");
  const auto domain = tf::testing::test_domain_id(45);
  const std::string base = tf::testing::source_path("configs/scenarios/thesis-5.6.3.yaml");
  // Long enough that neither vehicle is done when the other reaches the kill step (each
  // is its own lockstep loop: they start, and run, apart).
  const std::string duration = "20";
  const std::uint64_t steps = 1000;
  auto service = [&](const std::string& name, const std::string& core, const std::string& scenario,
                     std::vector<std::string> extra) {
    std::vector<std::string> args{
        "/bin/sh",
        "-c",
        "exec /usr/bin/taskset -c " + core + " \"$0\" \"$@\" 2>>" + (s.dir / (name + ".err")).string(),
        tf::testing::binary_path("services/" + name + "/trustfly-" + name),
        "--scenario",
        scenario,
        "--domain",
        std::to_string(domain),
        "--duration",
        duration};
    args.insert(args.end(), extra.begin(), extra.end());
    return std::make_unique<ChildProcess>(args);
  };
  // The vehicles' scenario files as a fleet manifest's (`trustfly up` writes the same).
  ASSERT_EQ(run({trustfly(), "sim", "--fleet", s.write("fleet.yaml", manifest_text("shared")).string(), "--duration",
                 duration, "--out", (s.dir / "fleet").string()},
                s, "scenarios"),
            0)
      << read_file(s.dir / "scenarios.err");
  const std::string pattern = (s.dir / "fleet" / "vehicle-{id}.yaml").string();
  auto scenario_of = [&](std::uint32_t id) {
    return (s.dir / "fleet" / ("vehicle-" + std::to_string(id) + ".yaml")).string();
  };
  ASSERT_TRUE(std::filesystem::exists(scenario_of(2))) << "trustfly sim --fleet --out writes the vehicles' scenarios";

  std::map<std::uint32_t, std::vector<trustfly_ControllerStatus>> rows;
  std::map<std::uint32_t, std::uint64_t> step_at_kill;
  {
    tf::dds::Participant participant({domain, {}});
    auto qos = tf::testing::keep_all_no_deadline();
    qos.late_joiner_depth = 64;
    tf::dds::Reader<trustfly_ControllerStatus> statuses(participant, tf::dds::topic_spec("controller_status"), qos);
    auto drain = [&] {
      statuses.take_each(
          [&](const trustfly_ControllerStatus& st, const dds_sample_info_t&) { rows[st.vehicle_id].push_back(st); });
    };
    auto learner = service("learner", "1", pattern, {"--vehicles", "1,2", "--vehicle-seed", "2=2"});
    std::vector<std::unique_ptr<ChildProcess>> peers, plants;
    for (std::uint32_t id : {1u, 2u}) {
      const std::vector<std::string> seed =
          id == 2 ? std::vector<std::string>{"--seed", "2"} : std::vector<std::string>{};
      auto controller_args = seed;
      controller_args.insert(controller_args.end(), {"--controller", "esn", "--learner", "sync"});
      peers.push_back(service("controller", "1", scenario_of(id), controller_args));
      peers.push_back(service("disturbance", "0", scenario_of(id), seed));
    }
    for (std::uint32_t id : {1u, 2u})
      plants.push_back(service("plant", "0", scenario_of(id),
                               id == 2 ? std::vector<std::string>{"--seed", "2"} : std::vector<std::string>{}));
    // Once both controllers have answered this step with their learner's readouts. The
    // vehicles run apart (each is its own lockstep loop), so each vehicle's step at the
    // kill is its own.
    const std::uint64_t kill_at = 150;
    bool killed = false;
    const auto give_up = std::chrono::steady_clock::now() + 200s;
    while (!(plants[0]->wait(0ms) && plants[1]->wait(0ms)) && std::chrono::steady_clock::now() < give_up) {
      statuses.wait(5ms);
      drain();
      if (!killed && !rows[1].empty() && !rows[2].empty() && rows[1].back().step >= kill_at &&
          rows[2].back().step >= kill_at) {
        ::kill(learner->pid(), SIGKILL);
        killed = true;
        statuses.wait(1ms);
        drain();  // what was answered before the kill
        for (std::uint32_t id : {1u, 2u}) step_at_kill[id] = rows[id].back().step;
      }
    }
    ASSERT_TRUE(killed) << read_file(s.dir / "learner.err");
    for (auto& p : plants) EXPECT_EQ(p->wait(30s), 0) << read_file(s.dir / "plant.err");
    for (auto& p : peers) EXPECT_EQ(p->wait(30s), 0) << read_file(s.dir / "controller.err");
    EXPECT_NE(learner->wait(10s).value_or(0), 0) << "the learner was killed";
    for (int i = 0; i < 15; ++i) {
      statuses.wait(20ms);
      drain();
    }
  }
  for (std::uint32_t id : {1u, 2u}) {
    SCOPED_TRACE("vehicle " + std::to_string(id));
    const auto& r = rows[id];
    ASSERT_EQ(r.size(), steps + 1) << "every step was answered";
    // A status still in flight at the kill may be answered with the last readout; every
    // step after the next one waits for the dead learner until its heartbeat lease runs
    // out, then flies the base law.
    const std::uint64_t killed_at = step_at_kill[id];
    ASSERT_LT(killed_at + 50, steps) << "the vehicle was almost done before the kill; nothing to see";
    std::size_t compensated_before = 0, compensated_after = 0, after = 0;
    for (const auto& st : r) {
      if (st.step <= killed_at) compensated_before += st.snapshot_version_applied > 0 ? 1u : 0u;
      if (st.step > killed_at + 1) {
        ++after;
        compensated_after += st.snapshot_version_applied > 0 ? 1u : 0u;
      }
    }
    EXPECT_GT(compensated_before, 50u) << "it flew with the shared learner's readouts";
    EXPECT_GT(after, 0u);
    EXPECT_EQ(compensated_after, 0u) << "it kept flying the dead learner's readouts (killed at its step " << killed_at
                                     << ")\n"
                                     << read_file(s.dir / "controller.err");
  }
  const std::string controllers = read_file(s.dir / "controller.err");
  EXPECT_NE(controllers.find("ESN compensation off"), std::string::npos) << controllers;
}

TEST(FleetSharedLearner, BadServedVehiclesAreRefusedNamingTheOption) {
  const Scratch s("fleet-shared-learner-args");
  ASSERT_EQ(run({trustfly(), "sim", "--fleet", s.write("fleet.yaml", manifest_text("shared")).string(), "--duration",
                 "0.1", "--out", (s.dir / "fleet").string()},
                s, "scenarios"),
            0)
      << read_file(s.dir / "scenarios.err");
  const std::string domain = std::to_string(tf::testing::test_domain_id(46));
  auto learner = [&](std::vector<std::string> args) {
    std::vector<std::string> argv{tf::testing::binary_path("services/learner/trustfly-learner"), "--domain", domain,
                                  "--peer-timeout", "1"};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto rc = run(argv, s, "learner");
    EXPECT_NE(rc.value_or(0), 0);
    return read_file(s.dir / "learner.err") + read_file(s.dir / "learner.out");
  };
  const std::string one = (s.dir / "fleet" / "vehicle-1.yaml").string();
  const std::string pattern = (s.dir / "fleet" / "vehicle-{id}.yaml").string();
  EXPECT_NE(learner({"--scenario", one, "--vehicles", "1,2"})
                .find("--scenario: with --vehicles, give each vehicle's "
                      "scenario file as a pattern with {id}"),
            std::string::npos);
  EXPECT_NE(learner({"--scenario", pattern, "--vehicles", "1,2", "--vehicle-seed", "3=7"})
                .find("--vehicle-seed 3=7: vehicle 3 is not in --vehicles 1,2"),
            std::string::npos);
  EXPECT_NE(learner({"--scenario", pattern, "--vehicles", "1,1"}).find("vehicle 1 listed twice"), std::string::npos);
  EXPECT_NE(learner({"--scenario", pattern, "--vehicles", "1", "--vehicle-seed", "1:7"}).find("expected ID=SEED"),
            std::string::npos);
  // A file that is another vehicle's: the learner would stamp and filter the wrong id.
  std::filesystem::copy_file(one, s.dir / "fleet" / "vehicle-9.yaml");
  EXPECT_NE(
      learner({"--scenario", pattern, "--vehicles", "1,9"}).find("is the scenario of vehicle 1, expected vehicle 9"),
      std::string::npos);
}
