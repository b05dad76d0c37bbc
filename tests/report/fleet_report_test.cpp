// `trustfly report` and `trustfly replay` on a fleet's recording (issue 18): two vehicles
// (different laws) flown by `trustfly up` from one manifest (real processes, lockstep
// over DDS), recorded by one logger into one MCAP file. The report draws both vehicles (a
// top view of every track, one error row and one page per vehicle) with the numbers
// `trustfly sim --fleet` computes for the same manifest (lockstep: the same doubles);
// `--vehicle N` reports one vehicle and names the vehicles present when N is not among
// them; `trustfly replay --vehicle 2` republishes only vehicle 2's samples, which a fresh
// logger records and the report finds to be vehicle 2's run.
#include <gtest/gtest.h>

#include <csignal>
#include <set>

#include <nlohmann/json.hpp>

#include "../integration/logger_harness.hpp"
#include "../integration/recorded_messages.hpp"
#include "cli_support.hpp"

using namespace std::chrono_literals;
using tf::testing::ChildProcess;
using tf::testing::read_csv;
using tf::testing::run_command;
using tf::testing::trustfly;
using nlohmann::json;

namespace {

/// The JSON of a command's output (its stdout and stderr: a warning may come first).
json parse_json(const std::string& output) {
  const auto at = output.find_first_of("[{");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no JSON in: " << output;
    return {};
  }
  return json::parse(output.substr(at));
}

/// The recorded fleet run and the embedded fleet's JSON, made once for every test here.
struct FleetRun {
  struct Dir {
    std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                ("tf-fleet-report-" + std::to_string(::getpid()));
    std::filesystem::path write(const std::string& name, const std::string& text) const {
      std::filesystem::create_directories(dir);
      std::ofstream(dir / name) << text;
      return dir / name;
    }
  } scratch;
  std::filesystem::path manifest;
  std::filesystem::path mcap;
  json sim;  ///< `trustfly sim --fleet` of the same manifest
  std::string failure;  ///< why there is no recording (the tests fail with it)
};

/// Removes the shared recording when the tests are done.
class RemoveFleetRun : public ::testing::Environment {
 public:
  void TearDown() override { std::filesystem::remove_all(FleetRun{}.scratch.dir); }
};
const auto* const kRemoveFleetRun = ::testing::AddGlobalTestEnvironment(new RemoveFleetRun);

const FleetRun& fleet_run() {
  static const FleetRun* run = [] {
    auto* r = new FleetRun;
    r->manifest = r->scratch.write(
        "fleet.yaml", "domain: 1\nscenario: " + tf::testing::source_path("configs/scenarios/thesis-5.6.3.yaml") +
                          "\n"
                          "vehicles:\n"
                          "  - id: 1\n"
                          "  - id: 2\n"
                          "    offset_ned_m: [0, 5, 0]\n"
                          "    seed: 2\n"
                          "    controller: adaptive\n"
                          "services:\n"
                          "  controller: {executable: trustfly-controller, args: [--controller, nominal], cpu: [1]}\n"
                          "  disturbance: {executable: trustfly-disturbance, cpu: [0]}\n"
                          "  plant: {executable: trustfly-plant, cpu: [0], after: [disturbance, logger]}\n"
                          "  logger: {executable: trustfly-logger, cpu: [1]}\n");
    const auto run_dir = r->scratch.dir / "run";
    const auto up = run_command(trustfly() + " up " + r->manifest.string() + " --domain " +
                                std::to_string(tf::testing::test_domain_id(61)) + " --duration 2 --run-dir " +
                                run_dir.string());
    if (up.exit_code != 0) r->failure = "trustfly up failed: " + up.output;
    r->mcap = run_dir / "run.mcap";
    const auto sim = run_command(trustfly() + " sim --fleet " + r->manifest.string() + " --duration 2 --json");
    if (sim.exit_code != 0) {
      r->failure += "trustfly sim --fleet failed: " + sim.output;
    } else {
      r->sim = parse_json(sim.output);
    }
    return r;
  }();
  return *run;
}

json embedded_summary(std::uint32_t vehicle) {
  for (const auto& v : fleet_run().sim.at("vehicles"))
    if (v.at("vehicle_id") == vehicle) return v.at("summary");
  ADD_FAILURE() << "no vehicle " << vehicle << " in " << fleet_run().sim.dump();
  return {};
}

void expect_same_metrics(const json& got, const json& want, const std::string& what) {
  for (const std::string key : {"mae_m", "rmse_m", "max_error_m", "final_error_m", "steps"})
    EXPECT_EQ(got.at(key), want.at(key)) << what << ": " << key;
}

}  // namespace

TEST(FleetReport, DrawsEveryVehicleWithTheEmbeddedFleetsNumbers) {
  const FleetRun& run = fleet_run();
  ASSERT_TRUE(run.failure.empty()) << run.failure;
  const auto out = tf::testing::test_dir("fleet");
  const auto report = run_command(trustfly() + " report " + run.mcap.string() + " --json --out " + out.string());
  ASSERT_EQ(report.exit_code, 0) << report.output;
  const json got = parse_json(report.output);
  ASSERT_EQ(got.at("vehicles").size(), 2u) << report.output;
  for (std::uint32_t id : {1u, 2u}) {
    const json& v = got.at("vehicles").at(id - 1);
    EXPECT_EQ(v.at("vehicle_id"), id);
    expect_same_metrics(v.at("summary"), embedded_summary(id), "vehicle " + std::to_string(id));
    EXPECT_EQ(v.at("summary").at("controller"), id == 1 ? "nominal" : "adaptive") << v;
    EXPECT_TRUE(std::filesystem::exists(out / ("vehicle-" + std::to_string(id)) / "index.html"));
    EXPECT_GT(std::filesystem::file_size(out / ("vehicle-" + std::to_string(id)) / "trajectory_2d.png"), 1000u);
  }
  // Two laws, two sets of errors: each row is its own vehicle's.
  EXPECT_NE(got.at("vehicles").at(0).at("summary").at("mae_m"), got.at("vehicles").at(1).at("summary").at("mae_m"));
  // The fleet metrics over the logged truth are the embedded fleet's.
  const json& want_fleet = run.sim.at("fleet");
  EXPECT_EQ(got.at("fleet").at("min_separation"), want_fleet.at("min_separation")) << report.output;
  EXPECT_EQ(got.at("fleet").at("near_misses"), want_fleet.at("near_misses"));

  // The top view draws both vehicles' tracks and references, from their own tables.
  EXPECT_GT(std::filesystem::file_size(out / "fleet_top_view.png"), 1000u);
  const std::string script = tf::testing::read_file(out / "fleet_top_view.gp");
  for (const char* name : {"fleet_tracks_v1.csv", "fleet_tracks_v2.csv", "vehicle 1 reference", "vehicle 2 reference"})
    EXPECT_NE(script.find(name), std::string::npos) << name << " not in the top view's script:\n" << script;
  const auto v1 = read_csv(out / "fleet_tracks_v1.csv");
  const auto v2 = read_csv(out / "fleet_tracks_v2.csv");
  ASSERT_EQ(v1.rows.size(), 101u);
  ASSERT_EQ(v2.rows.size(), 101u);
  // Vehicle 2 flies the same trajectory 5 m east (its offset_ned_m).
  EXPECT_NEAR(v2.at(0, "ref_e_m") - v1.at(0, "ref_e_m"), 5.0, 1e-9);
  EXPECT_NEAR(v2.at(100, "ref_n_m") - v1.at(100, "ref_n_m"), 0.0, 1e-9);

  const std::string page = tf::testing::read_file(out / "index.html");
  for (const char* text : {"vehicle-1/index.html", "vehicle-2/index.html", "fleet_top_view.png", "fleet_errors.csv"})
    EXPECT_NE(page.find(text), std::string::npos) << text;
  const auto errors = read_csv(out / "fleet_errors.csv");
  ASSERT_EQ(errors.rows.size(), 2u);
  EXPECT_EQ(errors.at(1, "vehicle_id"), 2.0);
  EXPECT_EQ(errors.at(1, "max_error_m"), embedded_summary(2).at("max_error_m").get<double>());
}

TEST(FleetReport, VehicleSelectsOneAndAnAbsentOneNamesThoseInTheFile) {
  const FleetRun& run = fleet_run();
  ASSERT_TRUE(run.failure.empty()) << run.failure;
  const auto out = tf::testing::test_dir("vehicle2");
  const auto report =
      run_command(trustfly() + " report " + run.mcap.string() + " --vehicle 2 --json --out " + out.string());
  ASSERT_EQ(report.exit_code, 0) << report.output;
  const json got = parse_json(report.output);
  ASSERT_EQ(got.size(), 1u) << report.output;  // one vehicle: `trustfly sim --json`'s list
  expect_same_metrics(got.at(0), embedded_summary(2), "--vehicle 2");
  EXPECT_FALSE(std::filesystem::exists(out / "vehicle-1"));
  EXPECT_FALSE(std::filesystem::exists(out / "fleet_top_view.png"));
  EXPECT_NE(tf::testing::read_file(out / "index.html").find("steps of vehicle 2"), std::string::npos);

  const auto absent = run_command(trustfly() + " report " + run.mcap.string() + " --vehicle 7 --out " +
                                  tf::testing::test_dir("vehicle7").string());
  EXPECT_NE(absent.exit_code, 0);
  EXPECT_NE(absent.output.find("no vehicle 7"), std::string::npos) << absent.output;
  EXPECT_NE(absent.output.find("vehicles in the file: 1, 2"), std::string::npos) << absent.output;
}

TEST(FleetReplay, VehicleRepublishesOnlyThatVehiclesSamples) {
  const FleetRun& run = fleet_run();
  ASSERT_TRUE(run.failure.empty()) << run.failure;
  const auto domain = tf::testing::test_domain_id(62);
  const auto out = run.scratch.dir / "replayed-v2.mcap";
  const char* streams = "trustfly/(state|reference|actuator|disturbance|controller)/.*";
  tf::dds::Participant watcher({domain, {}});
  ChildProcess logger(tf::testing::logger_command(out, domain, {"--stop-on", "", "--exclude", "trustfly/service/heartbeat"}));
  ASSERT_TRUE(tf::testing::wait_for_services(watcher, {"logger"}, trustfly_SERVICE_STATE_RUNNING, 60s));
  const auto replay = run_command(trustfly() + " replay " + run.mcap.string() + " --vehicle 2 --fast --topics '" +
                                  streams + "' --domain " + std::to_string(domain) +
                                  " --wait-for-readers 1 --wait-timeout 60 --json");
  ::kill(logger.pid(), SIGTERM);
  EXPECT_EQ(logger.wait(30s), 0);
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  const json summary = parse_json(replay.output);

  // What the source file holds of each vehicle on the replayed topics.
  std::map<std::uint32_t, std::uint64_t> per_vehicle;
  for (const auto& [topic, messages] : tf::testing::read_by_topic(run.mcap)) {
    if (topic.rfind("trustfly/service/", 0) == 0) continue;
    for (const auto& m : messages) ++per_vehicle[tf::testing::cdr_field<std::uint32_t>(m.cdr, 0)];
  }
  ASSERT_EQ(per_vehicle.size(), 2u);
  EXPECT_EQ(summary.at("messages"), per_vehicle.at(2)) << replay.output;
  EXPECT_EQ(summary.at("other_vehicles_skipped"), per_vehicle.at(1)) << replay.output;

  std::uint64_t recorded = 0;
  for (const auto& [topic, messages] : tf::testing::read_by_topic(out))
    for (const auto& m : messages) {
      EXPECT_EQ(tf::testing::cdr_field<std::uint32_t>(m.cdr, 0), 2u) << topic;
      ++recorded;
    }
  EXPECT_EQ(recorded, per_vehicle.at(2));
  // The replayed file is vehicle 2's run: the same metrics as the embedded vehicle 2.
  const auto report = run_command(trustfly() + " report " + out.string() + " --json --out " +
                                  tf::testing::test_dir("replayed").string());
  ASSERT_EQ(report.exit_code, 0) << report.output;
  expect_same_metrics(parse_json(report.output).at(0), embedded_summary(2), "replayed vehicle 2");

  const auto absent = run_command(trustfly() + " replay " + run.mcap.string() + " --vehicle 2,3 --fast --domain " +
                                  std::to_string(domain) + " --wait-for-readers 0");
  EXPECT_NE(absent.exit_code, 0);
  EXPECT_NE(absent.output.find("--vehicle 3"), std::string::npos) << absent.output;
  EXPECT_NE(absent.output.find("vehicles in the file: 1, 2"), std::string::npos) << absent.output;
}
