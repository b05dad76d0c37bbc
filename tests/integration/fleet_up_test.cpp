// `trustfly up` on a fleet manifest (issue 18): two vehicles' service sets and one logger
// from one manifest. Both vehicles fly to the end, the logger records both into one MCAP
// file, and the launcher's summary gives every vehicle's metrics and the fleet's exactly
// as `trustfly sim --fleet` computes them (lockstep: the same doubles). The vehicles fly
// 0.8 m apart on different seeds: a near-miss within the 1 m radius, the same in both.
#include <gtest/gtest.h>

#include <regex>

#include <nlohmann/json.hpp>

#include "../support/child_process.hpp"
#include "../support/logged_process.hpp"
#include "../support/paths.hpp"
#include "../support/scratch_dir.hpp"

using namespace std::chrono_literals;
using tf::testing::ChildProcess;
using tf::testing::read_file;
using tf::testing::Scratch;

namespace {

std::string trustfly() { return tf::testing::binary_path("services/trustfly/trustfly"); }

// Runs `argv` with stdout and stderr into <dir>/<tag>.out and .err; returns its exit code.
std::optional<int> run(const std::vector<std::string>& argv, const Scratch& s, const std::string& tag) {
  return tf::testing::run_logged(s.dir, tag, argv, 180s);
}

}  // namespace

TEST(FleetUp, TwoVehiclesFromOneManifestOneLoggerSameNumbersAsTheEmbeddedFleet) {
  const Scratch s("fleet-up");
  const std::string domain = std::to_string(tf::testing::test_domain_id(41));
  const auto manifest = s.write("fleet.yaml",
                                "domain: 1\n"
                                "scenario: " + tf::testing::source_path("configs/scenarios/thesis-5.6.3.yaml") + "\n"
                                "vehicles:\n"
                                "  - id: 1\n"
                                "  - id: 2\n"
                                "    offset_ned_m: [0, 0.8, 0]\n"
                                "    seed: 2\n"
                                "near_miss_radius_m: 1.0\n"
                                "services:\n"
                                "  controller: {executable: trustfly-controller, args: [--controller, nominal], cpu: [1]}\n"
                                "  disturbance: {executable: trustfly-disturbance, cpu: [0]}\n"
                                "  plant: {executable: trustfly-plant, cpu: [0], after: [disturbance, logger]}\n"
                                "  logger: {executable: trustfly-logger, cpu: [1]}\n");
  const std::string run_dir = (s.dir / "run").string();
  ASSERT_EQ(run({trustfly(), "up", manifest.string(), "--domain", domain, "--duration", "2", "--json", "--run-dir",
                 run_dir},
                s, "up"),
            0)
      << read_file(s.dir / "up.err");
  const std::string up_text = read_file(s.dir / "up.out");
  const auto up = nlohmann::json::parse(up_text);
  EXPECT_EQ(up.at("result"), "finished") << up_text;
  EXPECT_EQ(up.at("states"), 101) << up_text;
  std::vector<std::string> names;
  for (const auto& service : up.at("services")) {
    names.push_back(service.at("name"));
    EXPECT_EQ(service.at("exit"), "exited with code 0") << service;
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"controller-v1", "controller-v2", "disturbance-v1", "disturbance-v2",
                                             "logger", "plant-v1", "plant-v2"}));
  EXPECT_TRUE(std::filesystem::exists(s.dir / "run" / "vehicle-2.yaml"));

  // One recording holds both vehicles: 2 x 101 true states.
  ASSERT_EQ(run({trustfly(), "log", "info", run_dir + "/run.mcap", "--json"}, s, "info"), 0)
      << read_file(s.dir / "info.err");
  const std::string info = read_file(s.dir / "info.out");
  EXPECT_TRUE(std::regex_search(info, std::regex(R"re("trustfly/state/true"[^}]*"messages": 202)re"))) << info;

  ASSERT_EQ(run({trustfly(), "sim", "--fleet", manifest.string(), "--duration", "2", "--json"}, s, "sim"), 0)
      << read_file(s.dir / "sim.err");
  const std::string sim_text = read_file(s.dir / "sim.out");
  const auto sim = nlohmann::json::parse(sim_text);
  ASSERT_EQ(sim.at("vehicles").size(), 2u) << sim_text;
  EXPECT_EQ(sim.at("vehicles").at(1).at("vehicle_id"), 2);
  for (const std::string key : {"mae_m", "rmse_m", "max_error_m", "steps"})
    EXPECT_EQ(up.at("summary").at(0).at(key), sim.at("vehicles").at(0).at("summary").at(key)) << key;
  // Every vehicle's metrics, bit for bit (JSON numbers print every digit of the double).
  ASSERT_EQ(up.at("vehicles").size(), 2u) << up_text;
  for (std::size_t v = 0; v < 2; ++v) {
    const auto& mine = up.at("vehicles").at(v);
    const auto& embedded = sim.at("vehicles").at(v);
    for (const std::string key : {"vehicle_id", "controller", "seed", "offset_ned_m"})
      EXPECT_EQ(mine.at(key), embedded.at(key)) << "vehicle " << v + 1 << ": " << key;
    for (const std::string key : {"mae_m", "rmse_m", "max_error_m", "final_error_m", "steps", "all_finite"})
      EXPECT_EQ(mine.at("summary").at(key), embedded.at("summary").at(key)) << "vehicle " << v + 1 << ": " << key;
    EXPECT_EQ(mine.at("states"), 101) << mine;
    // The faults its controller reported (none here: no learner, no foreign writer).
    const auto& faults = mine.at("faults");
    for (const std::string key : {"snapshots_refused", "snapshots_foreign", "reports_foreign", "fallbacks_seen",
                                  "wire_samples_refused", "commands_replaced", "states_refused"})
      EXPECT_EQ(faults.at(key), 0) << "vehicle " << v + 1 << ": " << key;
  }
  const auto& fleet = sim.at("fleet");
  EXPECT_EQ(fleet.at("vehicles"), 2);
  EXPECT_EQ(fleet.at("min_separation").at("vehicles"), (nlohmann::json{1, 2}));
  const double separation_m = fleet.at("min_separation").at("distance_m");
  EXPECT_GT(separation_m, 0.0);
  EXPECT_LT(separation_m, 1.0);
  ASSERT_EQ(fleet.at("near_misses").size(), 1u) << sim_text;
  EXPECT_GT(fleet.at("near_misses").at(0).at("steps_inside_radius"), 0);
  // The launcher's fleet metrics are the embedded fleet's: the same code over the same states.
  EXPECT_EQ(up.at("fleet"), fleet) << up_text;

  // The text summary says it too.
  ASSERT_EQ(run({trustfly(), "up", manifest.string(), "--domain", domain, "--duration", "1", "--run-dir",
                 (s.dir / "run-text").string()},
                s, "up-text"),
            0)
      << read_file(s.dir / "up-text.err");
  const std::string text = read_file(s.dir / "up-text.out");
  EXPECT_NE(text.find("vehicle 2 (controller nominal, seed 2, offset [0, 0.8, 0] m):"), std::string::npos) << text;
  EXPECT_NE(text.find("fleet: 2 vehicles, minimum separation "), std::string::npos) << text;
  EXPECT_NE(text.find("near-misses (closer than 1.00 m): 1"), std::string::npos) << text;
  EXPECT_NE(text.find("controller faults: snapshots 0 applied, 0 refused"), std::string::npos) << text;
}
