// `trustfly up` on a fleet manifest (issue 18): two vehicles' service sets and one logger
// from one manifest. Both vehicles fly to the end, the logger records both into one MCAP
// file, and vehicle 1's metrics in the launcher's summary are those `trustfly sim --fleet`
// computes for it (lockstep: the same doubles); the embedded fleet reports the fleet
// metrics (the vehicles fly 5 m apart: no near-miss within 1 m).
#include <gtest/gtest.h>

#include <regex>

#include <nlohmann/json.hpp>

#include "../support/child_process.hpp"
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
  std::vector<std::string> args{"/bin/sh", "-c",
                                "exec \"$0\" \"$@\" >" + (s.dir / (tag + ".out")).string() + " 2>" +
                                    (s.dir / (tag + ".err")).string()};
  args.insert(args.end(), argv.begin(), argv.end());
  ChildProcess p(args);
  return p.wait(180s);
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
                                "    offset_ned_m: [0, 5, 0]\n"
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
  const auto& fleet = sim.at("fleet");
  EXPECT_EQ(fleet.at("vehicles"), 2);
  EXPECT_EQ(fleet.at("min_separation").at("vehicles"), (nlohmann::json{1, 2}));
  const double separation_m = fleet.at("min_separation").at("distance_m");
  EXPECT_GT(separation_m, 1.0);
  EXPECT_LT(separation_m, 5.5);
  EXPECT_TRUE(fleet.at("near_misses").empty()) << sim_text;
}
