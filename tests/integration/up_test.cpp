// `trustfly up` over real processes and real DDS (loopback, a domain per test):
//  (a) the default manifest, shortened, completes, prints the table, and its metrics are
//      those of `trustfly sim` for the same seed (lockstep is bit-identical);
//  (b) SIGTERM to the launcher mid-run stops every process it started;
//  (c) the plant killed mid-run: the launcher names it, exits non-zero, nothing remains;
//  (d) a service that cannot start (bad scenario, bad arguments, missing executable):
//      a clear error, nothing left running.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "../support/child_process.hpp"
#include "../support/scratch_dir.hpp"

using namespace std::chrono_literals;
using tf::testing::ChildProcess;
namespace fs = std::filesystem;

namespace {

std::string source(const std::string& rel) { return std::string(std::getenv("TRUSTFLY_SOURCE_DIR")) + "/" + rel; }
std::string binary(const std::string& rel) { return std::string(std::getenv("TRUSTFLY_BINARY_DIR")) + "/" + rel; }
std::string trustfly() { return binary("services/trustfly/trustfly"); }

using tf::testing::read_file;
using tf::testing::Scratch;

// Runs `argv` with stdout and stderr into files of the scratch directory.
std::unique_ptr<ChildProcess> run_to_files(const std::vector<std::string>& argv, const Scratch& s) {
  std::vector<std::string> args{"/bin/sh", "-c",
                                "exec \"$0\" \"$@\" >" + (s.dir / "out").string() + " 2>" + (s.dir / "err").string()};
  args.insert(args.end(), argv.begin(), argv.end());
  return std::make_unique<ChildProcess>(args);
}

// Waits until the file contains `text` (or the process ended); returns whether it does.
bool wait_for_text(const fs::path& file, const std::string& text, ChildProcess& process) {
  for (int i = 0; i < 6000; ++i) {
    if (read_file(file).find(text) != std::string::npos) return true;
    if (process.wait(0ms)) return read_file(file).find(text) != std::string::npos;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}

// The pids the launcher logged ("started <name> (pid N, ...").
std::map<std::string, pid_t> started_pids(const std::string& log) {
  std::map<std::string, pid_t> pids;
  const std::regex line(R"(\[trustfly\] started ([a-z0-9_-]+) \(pid ([0-9]+))");
  for (auto it = std::sregex_iterator(log.begin(), log.end(), line); it != std::sregex_iterator(); ++it)
    pids[(*it)[1]] = static_cast<pid_t>(std::stol((*it)[2]));
  return pids;
}

// Neither the process nor its process group (each service leads its own) exists.
void expect_gone(const std::map<std::string, pid_t>& pids) {
  for (const auto& [name, pid] : pids) {
    errno = 0;
    EXPECT_EQ(::kill(pid, 0), -1) << name << " (pid " << pid << ") is still running";
    EXPECT_EQ(errno, ESRCH) << name;
    errno = 0;
    EXPECT_EQ(::kill(-pid, 0), -1) << "process group of " << name << " (" << pid << ") still has members";
    EXPECT_EQ(errno, ESRCH) << name;
    EXPECT_FALSE(fs::exists("/proc/" + std::to_string(pid))) << name;
  }
}

// The metric columns of the controller's table row (everything but the "x real" column).
std::string table_row(const std::string& text, const std::string& controller) {
  const std::regex row("\n" + controller + R"( +1 +((?:-?[0-9.]+ +){10}-?[0-9.]+) +[0-9]+\n)");
  std::smatch m;
  return std::regex_search(text, m, row) ? m[1].str() : "<no " + controller + " row in:\n" + text + ">";
}

const std::string kScenario = "configs/scenarios/thesis-5.6.3.yaml";

TEST(Up, DefaultManifestFinishesWithTheMetricsOfTrustflySim) {
  Scratch s("default");
  const std::string domain = std::to_string(tf::testing::test_domain_id(31));
  const std::string logs = (s.dir / "logs").string();
  const std::string run_dir = (s.dir / "run").string();
  auto up = run_to_files({trustfly(), "up", source("deploy/default.yaml"), "--domain", domain, "--duration", "10",
                          "--log-dir", logs, "--run-dir", run_dir},
                         s);
  ASSERT_EQ(up->wait(120s), 0) << read_file(s.dir / "err");
  const std::string up_table = read_file(s.dir / "out");
  const std::string up_log = read_file(s.dir / "err");
  EXPECT_NE(up_table.find("trustfly up"), std::string::npos);
  EXPECT_NE(up_table.find(": finished"), std::string::npos) << up_table;
  // Each service's lines, prefixed with its name, and in its log file.
  for (const std::string name : {"plant", "controller", "disturbance", "learner", "logger"}) {
    EXPECT_NE(up_log.find("\n[" + name + "] "), std::string::npos) << name;
    EXPECT_NE(read_file(fs::path(logs) / (name + ".log")).find("[" + name + "]"), std::string::npos) << name;
    // Each service's memory in the summary.
    EXPECT_TRUE(std::regex_search(up_table, std::regex("  " + name + ": exited with code 0, peak RSS [0-9.]+ MB")))
        << name << "\n" << up_table;
  }
  EXPECT_NE(read_file(fs::path(logs) / "plant.log").find("scenario finished: 500 steps"), std::string::npos);
  // The logger recorded the run from step 0 (lockstep: it gets the first steps however
  // late it matched) with the scenario as metadata.
  Scratch info("loginfo");
  auto log_info = run_to_files({trustfly(), "log", "info", run_dir + "/run.mcap", "--json"}, info);
  ASSERT_EQ(log_info->wait(60s), 0) << read_file(info.dir / "err");
  const std::string info_json = read_file(info.dir / "out");
  EXPECT_TRUE(std::regex_search(info_json, std::regex(R"re("trustfly/state/true"[^}]*"messages": 501)re")))
      << info_json;
  EXPECT_NE(info_json.find("trustfly_run"), std::string::npos) << info_json;

  Scratch sim("sim");
  // The manifest flies the ESN controller with a synchronous learner on core 1.
  auto embedded = run_to_files(
      {trustfly(), "sim", source(kScenario), "--controller", "esn", "--seeds", "1", "--duration", "10"}, sim);
  ASSERT_EQ(embedded->wait(60s), 0);
  EXPECT_EQ(table_row(up_table, "esn"), table_row(read_file(sim.dir / "out"), "esn")) << up_table << up_log;

  // The JSON forms hold the same metrics (the same doubles) and published results.
  Scratch json("json");
  auto up_json = run_to_files({trustfly(), "up", source("deploy/default.yaml"), "--domain", domain, "--duration", "10",
                               "--json", "--run-dir", (json.dir / "run").string()},
                              json);
  ASSERT_EQ(up_json->wait(120s), 0) << read_file(json.dir / "err");
  auto sim_json = run_to_files(
      {trustfly(), "sim", source(kScenario), "--controller", "esn", "--seeds", "1", "--duration", "10", "--json"}, sim);
  ASSERT_EQ(sim_json->wait(60s), 0);
  const std::string a = read_file(json.dir / "out"), b = read_file(sim.dir / "out");
  const auto up_result = nlohmann::json::parse(a), sim_result = nlohmann::json::parse(b);
  EXPECT_EQ(up_result.at("result"), "finished") << a;
  EXPECT_EQ(up_result.at("states"), 501) << a;
  EXPECT_EQ(up_result.at("missing_states"), 0) << a;
  for (const std::string key : {"mae_m", "rmse_m", "max_error_m", "steps", "published"}) {
    EXPECT_EQ(up_result.at("summary").at(0).at(key), sim_result.at(0).at(key)) << key << "\n" << a;
  }
  // Issue #6's memory goal for the per-step services: at most 32 MB peak each.
  ASSERT_EQ(up_result.at("services").size(), 5u) << a;
  for (const auto& service : up_result.at("services")) {
    const std::string name = service.at("name");
    const double peak_mb = service.at("peak_rss_mb");
    EXPECT_GT(peak_mb, 1.0) << name;
    if (name == "plant" || name == "disturbance" || name == "controller") {
      EXPECT_LE(peak_mb, 32.0) << name;
    }
  }
}

TEST(Up, SigtermMidRunStopsEveryService) {
  Scratch s("sigterm");
  const std::string domain = std::to_string(tf::testing::test_domain_id(32));
  // 600 s of scenario: still flying when the signal comes.
  auto up = run_to_files({trustfly(), "up", source("deploy/default.yaml"), "--domain", domain, "--duration", "600",
                          "--run-dir", (s.dir / "run").string()},
                         s);
  ASSERT_TRUE(wait_for_text(s.dir / "err", "plant is ready", *up)) << read_file(s.dir / "err");
  const auto pids = started_pids(read_file(s.dir / "err"));
  ASSERT_EQ(pids.size(), 5u) << read_file(s.dir / "err");
  ::kill(up->pid(), SIGTERM);
  const auto code = up->wait(60s);
  ASSERT_TRUE(code.has_value()) << "the launcher did not stop";
  EXPECT_EQ(*code, 128 + SIGTERM);
  EXPECT_NE(read_file(s.dir / "out").find("stopped (stopped by SIGTERM)"), std::string::npos) << read_file(s.dir / "out");
  expect_gone(pids);
}

TEST(Up, KilledPlantIsReportedAndEverythingStops) {
  Scratch s("plantkill");
  const std::string domain = std::to_string(tf::testing::test_domain_id(33));
  auto up = run_to_files({trustfly(), "up", source("deploy/default.yaml"), "--domain", domain, "--duration", "600",
                          "--run-dir", (s.dir / "run").string()},
                         s);
  ASSERT_TRUE(wait_for_text(s.dir / "err", "plant is ready", *up)) << read_file(s.dir / "err");
  const auto pids = started_pids(read_file(s.dir / "err"));
  ASSERT_EQ(pids.count("plant"), 1u);
  ::kill(pids.at("plant"), SIGKILL);
  const auto code = up->wait(60s);
  ASSERT_TRUE(code.has_value()) << "the launcher did not stop";
  EXPECT_EQ(*code, 1);
  const std::string out = read_file(s.dir / "out");
  EXPECT_NE(out.find("failed (service 'plant' (trustfly-plant, pid " + std::to_string(pids.at("plant")) +
                     ") was killed by signal 9 (SIGKILL))"),
            std::string::npos)
      << out;
  expect_gone(pids);
}

TEST(Up, BadScenarioFailsBeforeAnythingStarts) {
  Scratch s("badscenario");
  fs::create_directories(s.dir / "scenarios");
  fs::create_directories(s.dir / "vehicles");
  s.write("scenarios/bad.yaml", read_file(source(kScenario)) + "contol_period_s: 0.01\n");
  fs::copy_file(source("configs/vehicles/thesis-ch5.yaml"), s.dir / "vehicles/thesis-ch5.yaml");
  const auto manifest = s.write("m.yaml", "domain: " + std::to_string(tf::testing::test_domain_id(34)) +
                                              "\nscenario: scenarios/bad.yaml\nservices:\n"
                                              "  - {executable: trustfly-controller}\n"
                                              "  - {executable: trustfly-plant, after: [controller]}\n");
  auto up = run_to_files({trustfly(), "up", manifest.string()}, s);
  const auto code = up->wait(60s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 1);
  const std::string err = read_file(s.dir / "err");
  EXPECT_NE(err.find((s.dir / "scenarios/bad.yaml").string() + ":"), std::string::npos) << err;
  EXPECT_NE(err.find("unknown key 'contol_period_s'"), std::string::npos) << err;
  EXPECT_TRUE(started_pids(err).empty()) << err;
}

// A vehicle that hits the ground too fast: the plant finishes the scenario (it rests
// where it hit), every service exits 0, and the launcher still says so in its table, its
// JSON and its exit code (4, as `trustfly sim`), so a script sees the crash.
TEST(Up, CrashedVehicleIsInTheSummaryAndTheExitCode) {
  Scratch s("crash");
  fs::create_directories(s.dir / "scenarios");
  fs::create_directories(s.dir / "vehicles");
  fs::copy_file(source("configs/vehicles/airsim-quad.yaml"), s.dir / "vehicles/airsim-quad.yaml");
  // Falling at 15 m/s from 1 m: no law can stop that before the ground.
  s.write("scenarios/falling.yaml",
          "name: falling\nvehicle: airsim-quad\nseed: 1\nduration_s: 1\ncontrol_period_s: 0.002\n"
          "physics_step_s: 0.001\ninitial_state: {position_ned_m: [0, 0, -1], velocity_ned_mps: [0, 0, 15]}\n"
          "trajectory:\n  - {type: hover, position_ned_m: [0, 0, -1], duration_s: 1}\n"
          "controllers: {default: nominal}\n");
  const auto manifest = s.write("m.yaml", "domain: " + std::to_string(tf::testing::test_domain_id(44)) +
                                              "\nmode: lockstep\nscenario: scenarios/falling.yaml\nservices:\n"
                                              "  controller: {executable: trustfly-controller}\n"
                                              "  disturbance: {executable: trustfly-disturbance}\n"
                                              "  plant: {executable: trustfly-plant, after: [disturbance]}\n");
  auto up = run_to_files({trustfly(), "up", manifest.string(), "--json"}, s);
  const auto code = up->wait(120s);
  ASSERT_TRUE(code.has_value()) << read_file(s.dir / "err");
  EXPECT_EQ(*code, 4) << read_file(s.dir / "err");
  const auto result = nlohmann::json::parse(read_file(s.dir / "out"));
  EXPECT_EQ(result.at("result"), "finished");
  EXPECT_EQ(result.at("exit_code"), 4);
  const auto& flown = result.at("summary").at(0);
  EXPECT_EQ(flown.at("crashes"), 1) << flown;
  EXPECT_GT(flown.at("crash").at("impact_speed_mps").get<double>(), 10.0) << flown;
  for (const auto& service : result.at("services")) EXPECT_EQ(service.at("exit"), "exited with code 0") << service;

  // The embedded run crashed the same way and exits the same.
  Scratch sim("crash-sim");
  auto embedded = run_to_files({trustfly(), "sim", (s.dir / "scenarios/falling.yaml").string(), "--json"}, sim);
  ASSERT_EQ(embedded->wait(60s), 4) << read_file(sim.dir / "err");
  const auto sim_crash = nlohmann::json::parse(read_file(sim.dir / "out")).at(0).at("crash");
  EXPECT_NEAR(flown.at("crash").at("time_s").get<double>(), sim_crash.at("time_s").get<double>(), 5e-4);
  EXPECT_NEAR(flown.at("crash").at("impact_speed_mps").get<double>(), sim_crash.at("impact_speed_mps").get<double>(),
              5e-3);
}

TEST(Up, ServiceThatCannotStartStopsTheOthers) {
  Scratch s("badargs");
  const auto manifest = s.write("m.yaml", "domain: " + std::to_string(tf::testing::test_domain_id(35)) +
                                              "\nscenario: " + source(kScenario) +
                                              "\nservices:\n"
                                              "  disturbance: {executable: trustfly-disturbance}\n"
                                              "  controller:\n"
                                              "    executable: trustfly-controller\n"
                                              "    args: [--no-such-option]\n"
                                              "    after: [disturbance]\n"
                                              "  plant: {executable: trustfly-plant, after: [controller]}\n");
  auto up = run_to_files({trustfly(), "up", manifest.string()}, s);
  const auto code = up->wait(60s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 1);
  const std::string err = read_file(s.dir / "err"), out = read_file(s.dir / "out");
  const auto pids = started_pids(err);
  EXPECT_EQ(pids.size(), 2u) << err;   // disturbance, controller; never the plant
  EXPECT_EQ(pids.count("plant"), 0u) << err;
  EXPECT_NE(err.find("[controller] "), std::string::npos) << err;  // its own complaint, prefixed
  EXPECT_NE(out.find("service 'controller' (trustfly-controller, pid"), std::string::npos) << out;
  EXPECT_NE(out.find("before it was ready"), std::string::npos) << out;
  expect_gone(pids);
}

TEST(Up, MissingExecutableIsAClearError) {
  Scratch s("noexe");
  // A launcher without the service binaries beside it or in its "build tree".
  fs::create_directories(s.dir / "services/trustfly");
  fs::copy_file(trustfly(), s.dir / "services/trustfly/trustfly");
  auto up = run_to_files({(s.dir / "services/trustfly/trustfly").string(), "up", source("deploy/default.yaml"),
                          "--domain", std::to_string(tf::testing::test_domain_id(36))},
                         s);
  const auto code = up->wait(60s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 1);
  const std::string err = read_file(s.dir / "err");
  EXPECT_NE(err.find("cannot find the service executable 'trustfly-controller'"), std::string::npos) << err;
  EXPECT_NE(err.find((s.dir / "services/controller/trustfly-controller").string()), std::string::npos) << err;
  EXPECT_TRUE(started_pids(err).empty()) << err;
}

TEST(Up, FrozenPlantMeansFailsafeThenTheLauncherKillsItAndFails) {
  // Real time: the plant freezes (SIGSTOP: its process, heartbeat thread included, stops).
  // The controller, whose measured states stop coming, flies its failsafe; the launcher,
  // whose heartbeats from the plant stop, kills it after silence_timeout_s and fails the
  // run, stopping everything.
  Scratch s("plantfrozen");
  const auto manifest = s.write(
      "m.yaml", "domain: " + std::to_string(tf::testing::test_domain_id(39)) + "\nmode: realtime\nscenario: " +
                    source("configs/scenarios/hover.yaml") +
                    "\nservices:\n"
                    "  disturbance: {executable: trustfly-disturbance, cpu: [0]}\n"
                    "  controller: {executable: trustfly-controller, cpu: [1]}\n"
                    "  plant: {executable: trustfly-plant, cpu: [0], after: [disturbance], silence_timeout_s: 2}\n");
  auto up = run_to_files({trustfly(), "up", manifest.string(), "--duration", "600"}, s);
  ASSERT_TRUE(wait_for_text(s.dir / "err", "plant is running: the scenario started", *up)) << read_file(s.dir / "err");
  // Pacing, not a threshold: the real-time plant says RUNNING at its first tick; let the
  // controller fly on its states for a while before they stop.
  std::this_thread::sleep_for(1s);
  const auto pids = started_pids(read_file(s.dir / "err"));
  ASSERT_EQ(pids.count("plant"), 1u) << read_file(s.dir / "err");
  ::kill(pids.at("plant"), SIGSTOP);
  const auto code = up->wait(60s);
  ASSERT_TRUE(code.has_value()) << "the launcher did not stop";
  EXPECT_EQ(*code, 1);
  const std::string out = read_file(s.dir / "out"), err = read_file(s.dir / "err");
  const auto frozen = err.find("plant (pid " + std::to_string(pids.at("plant")) + "): no heartbeat for");
  ASSERT_NE(frozen, std::string::npos) << err;
  // The failsafe came before the kill: the controller noticed the missing states itself.
  const auto failsafe = err.find("measured state missed its deadline");
  ASSERT_NE(failsafe, std::string::npos) << err;
  EXPECT_LT(failsafe, frozen) << err;
  EXPECT_NE(out.find("failed (service 'plant' (trustfly-plant, pid " + std::to_string(pids.at("plant")) +
                     ") was killed by signal 9 (SIGKILL) by the launcher: no heartbeat for"),
            std::string::npos)
      << out;
  expect_gone(pids);
}

TEST(Up, KilledLearnerIsRestartedAndItsSnapshotsReadopted) {
  // Real time (the flight goes on while the learner is down): the ESN controller with an
  // asynchronous learner that the launcher restarts on failure. Killed mid-flight, the
  // controller flies its base law, the supervisor starts a new learner run, and the
  // controller adopts that run's snapshots (its versions start at 1 again).
  Scratch s("learnerkill");
  const double duration_s = 14.0;
  const auto manifest = s.write(
      "m.yaml", "domain: " + std::to_string(tf::testing::test_domain_id(37)) + "\nmode: realtime\nscenario: " +
                    source(kScenario) +
                    "\nservices:\n"
                    "  disturbance: {executable: trustfly-disturbance, cpu: [0]}\n"
                    "  controller: {executable: trustfly-controller, args: [--controller, esn], cpu: [0]}\n"
                    "  learner:\n"
                    "    executable: trustfly-learner\n"
                    "    cpu: [1]\n"
                    "    restart: {policy: on-failure, backoff_s: 0.5, max_restarts: 2}\n"
                    "  plant: {executable: trustfly-plant, cpu: [0], after: [disturbance]}\n");
  auto up = run_to_files({trustfly(), "up", manifest.string(), "--duration", std::to_string(duration_s), "--json"}, s);
  ASSERT_TRUE(wait_for_text(s.dir / "err", "plant is ready", *up)) << read_file(s.dir / "err");
  std::this_thread::sleep_for(4s);  // a third of the flight with the learner
  const auto pids = started_pids(read_file(s.dir / "err"));
  ASSERT_EQ(pids.count("learner"), 1u) << read_file(s.dir / "err");
  ::kill(pids.at("learner"), SIGKILL);
  const auto code = up->wait(120s);
  ASSERT_TRUE(code.has_value()) << "the launcher did not stop";
  const std::string out = read_file(s.dir / "out"), err = read_file(s.dir / "err");
  EXPECT_EQ(*code, 0) << out << err;
  const auto result = nlohmann::json::parse(out);
  const auto& services = result.at("services");
  const auto learner = std::find_if(services.begin(), services.end(), [](const auto& t) { return t.at("name") == "learner"; });
  ASSERT_NE(learner, services.end()) << out;
  EXPECT_EQ(learner->at("restarts"), 1) << out;
  // The base law while the learner was silent; the new run's reports, then its snapshots
  // back in use. (Whether the silence is logged before the new run's first report depends
  // on where the kill found the controller: already on the base law, in a state-deadline
  // failsafe of a loaded machine, it says nothing new until the new run is in.)
  EXPECT_NE(err.find("ESN compensation off, flying the base law (learner"), std::string::npos) << err;
  const auto new_run = err.find("reports from a new learner run");
  ASSERT_NE(new_run, std::string::npos) << err;
  EXPECT_NE(err.find("ESN compensation back on", new_run), std::string::npos) << err;
  expect_gone(started_pids(err));
  // The summary's notes carry the plant's and the controller's measured loop latency
  // (state -> command, p50 <= p99 <= max, positive: zeros mean nobody measured).
  std::string notes;
  for (const auto& note : result.at("notes")) notes += note.get<std::string>() + "\n";
  for (const char* who : {"plant realtime: [^\n]*latency p50/p99/max ",
                          "controller: [^\n]*loop latency state->command p50/p99/max "}) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(notes, m, std::regex(std::string(who) + "([0-9.]+)/([0-9.]+)/([0-9.]+) us")))
        << who << "\n" << out;
    const double p50 = std::stod(m[1].str()), p99 = std::stod(m[2].str()), max = std::stod(m[3].str());
    EXPECT_GT(p50, 0.0) << m[0];
    EXPECT_LE(p50, p99) << m[0];
    EXPECT_LE(p99, max) << m[0];
  }

  // The flight stays within the nominal law's error.
  Scratch sim("learnerkill-sim");
  auto nominal = run_to_files({trustfly(), "sim", source(kScenario), "--controller", "nominal", "--seeds", "1",
                               "--duration", std::to_string(duration_s), "--json"},
                              sim);
  ASSERT_EQ(nominal->wait(60s), 0);
  const std::string nominal_json = read_file(sim.dir / "out");
  const auto flown = result.at("summary").at(0).at("mae_m").get<std::vector<double>>();
  const auto bound = nlohmann::json::parse(nominal_json).at(0).at("mae_m").get<std::vector<double>>();
  ASSERT_EQ(flown.size(), 3u) << out;
  ASSERT_EQ(bound.size(), 3u) << nominal_json;
  for (std::size_t i = 0; i < 2; ++i) EXPECT_LT(flown[i], bound[i]) << "axis " << i << "\n" << out;
  EXPECT_LT(flown[2], 2.0 * bound[2]) << out;  // z carries no disturbance (see learner_test)
}

}  // namespace
