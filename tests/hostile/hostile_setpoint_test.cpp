// A hostile participant against the real stack: `trustfly up` runs the offboard set of
// deploy/foreign-reference.yaml (plant, disturbance, controller; loopback, a domain per
// test) while tests/hostile/setpoint_attacker.cpp publishes on
// trustfly/reference/setpoint. The set runs in lockstep: a real-time run on a loaded
// machine misses its deadlines (and flies the deadline failsafe), which would measure
// the machine instead of the attacks. Attacks run from 5 s to 8 s of the 9 s flight, so
// the controller has taken every bad sample before its last status. Three runs:
//   clean    the valid stream only (the scenario's own trajectory): the baseline;
//   attacks  the same stream with bursts of every attack in between: no service dies,
//            the run finishes, the error stays within kErrorFactor of the clean run,
//            and every bad sample written is counted under its reason in the
//            controller's status (except a mode outside the enum, which Cyclone's
//            reader drops while deserialising: it never reaches the controller);
//   stream   only NaN setpoints from 5 s to 8 s: the controller flies the failsafe
//            (level, then descent), never a non-finite command, the vehicle does not
//            crash, and every NaN sample is counted.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "../support/child_process.hpp"
#include "../support/paths.hpp"
#include "tf/dds/endpoint.hpp"

using namespace std::chrono_literals;
using tf::testing::binary_path;
using tf::testing::ChildProcess;
using tf::testing::source_path;
namespace fs = std::filesystem;

namespace {

/// control::SetpointReject::kWrongVehicle, as the attacker reports it.
constexpr std::size_t kWrongVehicleReason = 1;

/// The attacked run's MAE (norm over the three axes) may be at most this many times the
/// clean run's, plus kErrorSlack_m: the attacks must not steer the vehicle.
constexpr double kErrorFactor = 1.5;
constexpr double kErrorSlack_m = 0.01;

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Flight {
  int up_exit = -1, attacker_exit = -1;
  std::string up_out, up_err, attacker_out;
  std::vector<trustfly_ControllerStatus> statuses;  // in arrival order
  std::map<std::size_t, std::uint64_t> sent;         // reason number -> samples written
  std::uint64_t sent_valid = 0;
  double mae_norm_m = NAN;
};

Flight fly(const std::string& tag, const std::string& attacks, std::uint32_t domain) {
  const fs::path dir = fs::temp_directory_path() / ("tf-hostile-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  Flight run;
  {
    tf::dds::Participant participant({domain, {}});
    tf::dds::QosOverrides keep_all;
    keep_all.deadline = std::chrono::nanoseconds(0);
    keep_all.history_depth = 0;
    tf::dds::Reader<trustfly_ControllerStatus> status(participant, tf::dds::topic_spec("controller_status"), keep_all);
    auto to_files = [&](const std::vector<std::string>& argv, const std::string& name) {
      std::vector<std::string> args{"/bin/sh", "-c",
                                    "exec \"$0\" \"$@\" >" + (dir / (name + ".out")).string() + " 2>" +
                                        (dir / (name + ".err")).string()};
      args.insert(args.end(), argv.begin(), argv.end());
      return std::make_unique<ChildProcess>(args);
    };
    // The attacker first: the set starts once a writer of the setpoint topic is discovered.
    // deploy/foreign-reference.yaml, in lockstep.
    std::ofstream(dir / "manifest.yaml")
        << "description: deploy/foreign-reference.yaml in lockstep, for the hostile test\n"
        << "domain: 49\nmode: lockstep\nscenario: " << source_path("configs/scenarios/hover.yaml") << "\n"
        << "foreign_roles: [trustfly/reference/setpoint]\nforeign_timeout_s: 60\n"
        << "services:\n"
        << "  controller: {executable: trustfly-controller, cpu: [1]}\n"
        << "  disturbance: {executable: trustfly-disturbance, cpu: [0]}\n"
        << "  plant: {executable: trustfly-plant, cpu: [0], after: [disturbance]}\n";
    auto attacker = to_files({binary_path("tests/hostile/setpoint-attacker"), "--domain", std::to_string(domain),
                              "--scenario", source_path("configs/scenarios/hover.yaml"), "--attacks", attacks,
                              "--start-s", "5", "--stop-s", "8", "--burst", "10", "--timeout-s", "120"},
                             "attacker");
    auto up = to_files({binary_path("services/trustfly/trustfly"), "up", (dir / "manifest.yaml").string(),
                        "--domain", std::to_string(domain), "--duration", "9", "--json", "--log-dir",
                        (dir / "logs").string()},
                       "up");
    const auto give_up = std::chrono::steady_clock::now() + 150s;
    std::optional<int> code;
    while (!(code = up->wait(0ms)) && std::chrono::steady_clock::now() < give_up) {
      status.wait(50ms);
      status.take_each([&](const trustfly_ControllerStatus& s, const dds_sample_info_t&) { run.statuses.push_back(s); },
                       1u << 16);
    }
    run.up_exit = code.value_or(-1);
    run.attacker_exit = attacker->wait(30s).value_or(-1);
    status.take_each([&](const trustfly_ControllerStatus& s, const dds_sample_info_t&) { run.statuses.push_back(s); },
                     1u << 16);
  }
  run.up_out = read_file(dir / "up.out");
  run.up_err = read_file(dir / "up.err");
  run.attacker_out = read_file(dir / "attacker.out");
  const std::regex sent(R"(sent ([0-9]+) [^\n]* ([0-9]+)\n)");
  for (auto it = std::sregex_iterator(run.attacker_out.begin(), run.attacker_out.end(), sent);
       it != std::sregex_iterator(); ++it)
    run.sent[std::stoul((*it)[1])] = std::stoull((*it)[2]);
  std::smatch m;
  if (std::regex_search(run.attacker_out, m, std::regex(R"(sent valid ([0-9]+))"))) run.sent_valid = std::stoull(m[1]);
  const auto up = nlohmann::json::parse(run.up_out, nullptr, /*allow_exceptions=*/false);
  if (up.is_object() && up.contains("summary") && !up["summary"].empty()) {
    const auto& mae = up["summary"][0]["mae_m"];
    const double x = mae[0].get<double>(), y = mae[1].get<double>(), z = mae[2].get<double>();
    run.mae_norm_m = std::sqrt(x * x + y * y + z * z);
  }
  fs::remove_all(dir);
  return run;
}

void expect_finished_cleanly(const Flight& run) {
  EXPECT_EQ(run.up_exit, 0) << run.up_out << "\n" << run.up_err;
  EXPECT_NE(run.up_out.find("\"result\": \"finished\""), std::string::npos) << run.up_out;
  // Every service of the set exited 0 (none died, none was restarted).
  const auto up = nlohmann::json::parse(run.up_out, nullptr, /*allow_exceptions=*/false);
  ASSERT_TRUE(up.is_object()) << run.up_out;
  for (const std::string name : {"plant", "controller", "disturbance"}) {
    bool exited_cleanly = false;
    for (const auto& service : up["services"])
      if (service["name"] == name) exited_cleanly = service["restarts"] == 0 && service["exit"] == "exited with code 0";
    EXPECT_TRUE(exited_cleanly) << name << "\n" << run.up_out;
  }
  EXPECT_EQ(run.up_out.find("crashed"), std::string::npos) << run.up_out;
  EXPECT_EQ(run.attacker_exit, 0) << run.attacker_out;
  ASSERT_FALSE(run.statuses.empty());
  for (const auto& s : run.statuses) {
    ASSERT_EQ(s.commands_replaced, 0u) << "step " << s.step;  // the law never produced a bad command
    for (const double e : s.position_error_ned_m) ASSERT_TRUE(std::isfinite(e)) << "step " << s.step;
  }
}

/// "N samples of other vehicles dropped" from a service's last heartbeat (`up --json`).
std::uint64_t foreign_vehicle_samples_dropped(const Flight& run, const std::string& service) {
  const auto up = nlohmann::json::parse(run.up_out, nullptr, /*allow_exceptions=*/false);
  if (!up.is_object()) return 0;
  for (const auto& s : up["services"]) {
    if (s["name"] != service) continue;
    const std::string detail = s.value("last_heartbeat_detail", std::string());
    std::smatch m;
    if (std::regex_search(detail, m, std::regex(R"(([0-9]+) samples of other vehicles dropped)")))
      return std::stoull(m[1]);
  }
  return 0;
}

const trustfly_ControllerStatus& newest(const Flight& run) {
  const trustfly_ControllerStatus* n = &run.statuses.front();
  for (const auto& s : run.statuses)
    if (s.step >= n->step) n = &s;
  return *n;
}

TEST(HostileSetpoints, AttacksAreRefusedCountedAndDoNotSteerTheVehicle) {
  const Flight clean = fly("clean", "none", tf::testing::test_domain_id(61));
  expect_finished_cleanly(clean);
  ASSERT_TRUE(std::isfinite(clean.mae_norm_m)) << clean.up_out;
  EXPECT_GT(clean.sent_valid, 100u);
  EXPECT_EQ(newest(clean).setpoints_rejected, 0u);
  EXPECT_TRUE(newest(clean).external_reference_active);

  const Flight attacked = fly("attacks", "all", tf::testing::test_domain_id(62));
  expect_finished_cleanly(attacked);
  ASSERT_TRUE(std::isfinite(attacked.mae_norm_m)) << attacked.up_out;
  EXPECT_LE(attacked.mae_norm_m, kErrorFactor * clean.mae_norm_m + kErrorSlack_m)
      << "clean MAE " << clean.mae_norm_m << " m, attacked " << attacked.mae_norm_m << " m";
  const trustfly_ControllerStatus& s = newest(attacked);
  ASSERT_EQ(attacked.sent.size(), 9u) << attacked.attacker_out;  // the 12 attacks provoke 9 reasons
  // A mode outside the enum is dropped by DDS before the controller could see it.
  EXPECT_TRUE(std::regex_search(attacked.attacker_out, std::regex("undeliverable [1-9]"))) << attacked.attacker_out;
  std::uint64_t total = 0;
  for (const auto& [reason, count] : attacked.sent) {
    if (reason == kWrongVehicleReason) {
      // The controller serves one vehicle: DDS drops other vehicles' samples before they
      // reach it (libs/dds vehicle scope), and its FINISHED heartbeat counts them.
      EXPECT_EQ(s.setpoints_rejected_by_reason[reason], 0u);
      EXPECT_GE(foreign_vehicle_samples_dropped(attacked, "controller"), count) << attacked.up_out;
      continue;
    }
    EXPECT_EQ(s.setpoints_rejected_by_reason[reason], count) << "reason " << reason << "\n" << attacked.attacker_out;
    total += count;
  }
  EXPECT_EQ(s.setpoints_rejected, total);
  EXPECT_FALSE(s.reference_failsafe_active) << "valid setpoints kept coming";
  EXPECT_NE(std::string(s.last_setpoint_reject_reason), "");
  for (const auto& st : attacked.statuses) {
    ASSERT_NE(st.mode, trustfly_CONTROL_MODE_FAILSAFE_LEVEL) << "step " << st.step;
  }
  std::printf("clean MAE %.4f m, attacked MAE %.4f m, %llu bad samples refused\n", clean.mae_norm_m,
              attacked.mae_norm_m, static_cast<unsigned long long>(total));
}

TEST(HostileSetpoints, AStreamOfBadSetpointsEndsInTheFailsafe) {
  const Flight run = fly("stream", "stream", tf::testing::test_domain_id(63));
  expect_finished_cleanly(run);
  const trustfly_ControllerStatus& s = newest(run);
  ASSERT_EQ(run.sent.count(static_cast<std::size_t>(5)), 1u) << run.attacker_out;  // kNotFinite
  EXPECT_EQ(s.setpoints_rejected_by_reason[5], run.sent.at(5));
  bool level = false, descent = false, flagged = false;
  for (const auto& st : run.statuses) {
    flagged = flagged || st.reference_failsafe_active;
    level = level || st.mode == trustfly_CONTROL_MODE_FAILSAFE_LEVEL;
    descent = descent || st.mode == trustfly_CONTROL_MODE_FAILSAFE_DESCENT;
  }
  EXPECT_TRUE(flagged);
  EXPECT_TRUE(level);
  EXPECT_TRUE(descent);
  EXPECT_FALSE(s.reference_failsafe_active) << "valid setpoints after 8 s end it";
  EXPECT_NE(run.up_out.find("the failsafe flew"), std::string::npos) << run.up_out;
}

}  // namespace
