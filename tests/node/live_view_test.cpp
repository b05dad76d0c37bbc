// trustfly-viewer with Foxglove's own client during a real-time flight (`trustfly up`:
// plant, disturbance, controller, logger and viewer as processes on real DDS):
//  - a FoxgloveClient (@foxglove/ws-protocol over `ws`, tests/node/live_view.mjs) decodes
//    every live message with the schema the viewer advertised; each per-step message is
//    byte-for-byte what the logger recorded for the same topic, vehicle and step (decoded
//    by Foxglove's MCAP reader, read_mcap.mjs), with the same source timestamp;
//  - the client steers: a setpoint and a ground-effect model go through, a malformed
//    setpoint is refused with a status naming the field, and the recording shows both
//    and the controller following the external reference;
//  - a second client stalls mid-flight: the viewer drops its samples (reported to it as a
//    status) and the flight loses nothing: no missing step in the recording (counts, not
//    wall-clock limits; its deadline figures with stalled clients: bench/viewer/bench-viewer).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "../support/child_process.hpp"
#include "../support/paths.hpp"
#include "../support/shell_command.hpp"
#include "decoded_lines.hpp"
#include "viewer_flight.hpp"

using namespace std::chrono_literals;
using tf::testing::binary_path;
using tf::testing::ChildProcess;
using tf::testing::Decoded;
using tf::testing::read_file;
using tf::testing::require_node_packages;
using tf::testing::Scratch;
using tf::testing::source_path;
using tf::testing::start;
using tf::testing::wait_for_port;
namespace fs = std::filesystem;

namespace {

const std::set<std::string> kPerStepTopics{"trustfly/state/true", "trustfly/state/measured",
                                           "trustfly/actuator/command", "trustfly/disturbance/wrench",
                                           "trustfly/controller/status"};

std::string field(const Decoded& d, const std::string& path) {
  const auto it = d.fields.find(path);
  return it == d.fields.end() ? "<no " + path + ">" : it->second;
}

}  // namespace

TEST(LiveView, FoxgloveClientSeesWhatTheLoggerRecordsAndAStalledClientCostsTheFlightNothing) {
  require_node_packages();
  Scratch s("viewer-live");
  const auto port_file = s.dir / "port";
  std::ofstream(s.dir / "m.yaml") << tf::testing::flight_manifest(
      tf::testing::test_domain_id(41), port_file,
      "--allow-publish, --queue-depth, \"16\", --stats, " + (s.dir / "viewer.json").string());
  auto up = start({binary_path("services/trustfly/trustfly"), "up", (s.dir / "m.yaml").string(), "--duration", "10",
                   "--run-dir", (s.dir / "run").string(), "--json"},
                  s.dir, "up");
  const int port = wait_for_port(port_file, *up);
  ASSERT_GT(port, 0) << read_file(s.dir / "up.err");
  const std::string url = "ws://127.0.0.1:" + std::to_string(port);

  const std::string node_dir = source_path("tests/node");
  auto live = start({"node", "live_view.mjs", url, "--seconds", "4", "--publish-after", "trustfly/actuator/command",
                     "--publish", R"(trustfly/reference/setpoint={"mode":0,"position_ned_m":[0,0]})",
                     "--publish", R"(trustfly/reference/setpoint={"mode":0,"position_ned_m":[0.5,0.25,-1.5]})",
                     "--publish", R"(trustfly/disturbance/ground_effect_selection={"model":"GROUND_EFFECT_CHEESEMAN_BENNETT"})"},
                    s.dir, "live", node_dir);
  // Stalls once the flight runs (its first command), for 4 s of it.
  auto stuck = start({"node", "live_view.mjs", url, "--seconds", "4", "--stuck", "--stall-topic",
                      "trustfly/actuator/command", "--quiet"},
                     s.dir, "stuck", node_dir);
  ASSERT_EQ(live->wait(120s), 0) << read_file(s.dir / "live.err");
  ASSERT_EQ(stuck->wait(120s), 0) << read_file(s.dir / "stuck.err") << read_file(s.dir / "stuck.out");
  const auto code = up->wait(120s);
  ASSERT_TRUE(code.has_value()) << "the launcher did not stop";
  ASSERT_EQ(*code, 0) << read_file(s.dir / "up.out") << read_file(s.dir / "up.err");

  // The recording, through Foxglove's MCAP reader.
  const auto recorded =
      tf::testing::run_shell("cd " + node_dir + " && node read_mcap.mjs " + (s.dir / "run/run.mcap").string() + " 2>&1");
  ASSERT_EQ(recorded.exit_code, 0) << recorded.output.substr(0, 2000);
  std::string summary;
  const auto recorded_messages = tf::testing::parse_decoded_lines(recorded.output, summary);
  // Keyed by the source timestamp too: a real-time controller can write two commands and
  // statuses for one step (the answer, then a failsafe repeat after a missed deadline).
  std::map<std::tuple<std::string, std::string, std::string, std::string>, const Decoded*> by_step;
  for (const auto& d : recorded_messages)
    if (kPerStepTopics.count(d.topic)) by_step[{d.topic, field(d, "vehicle_id"), field(d, "step"), d.time_b}] = &d;

  const std::string live_out = read_file(s.dir / "live.out");
  const auto live_messages = tf::testing::parse_decoded_lines(live_out, summary);
  std::map<std::string, std::size_t> matched;
  std::size_t per_step = 0;
  for (const auto& d : live_messages) {
    if (!kPerStepTopics.count(d.topic)) continue;
    ++per_step;
    const auto it = by_step.find({d.topic, field(d, "vehicle_id"), field(d, "step"), d.time_b});
    ASSERT_NE(it, by_step.end()) << d.topic << " step " << field(d, "step") << " source timestamp " << d.time_b
                                 << " is live but not in the recording";
    EXPECT_EQ(d.fields_text, it->second->fields_text) << d.topic << " step " << field(d, "step");
    ++matched[d.topic];
  }
  // 4 s of a 500 Hz flight: every per-step topic was seen live, thousands of steps in all.
  for (const auto& topic : kPerStepTopics) EXPECT_GT(matched[topic], 100u) << topic << "\n" << live_out.substr(0, 3000);
  EXPECT_GT(per_step, 2500u);

  // Steering: accepted messages were published and recorded; the bad one was refused.
  EXPECT_NE(live_out.find("SERVERINFO name=trustfly-viewer capabilities=clientPublish"), std::string::npos);
  EXPECT_NE(live_out.find("STATUS 2 message on 'trustfly/reference/setpoint': position_ned_m: expected an array of 3 "
                          "numbers, got [0,0]"),
            std::string::npos)
      << live_out.substr(0, 2000);
  bool setpoint = false, selection = false, followed = false, cheeseman = false;
  for (const auto& d : recorded_messages) {
    if (d.topic == "trustfly/reference/setpoint" && field(d, "position_ned_m[0]") == "0.5" &&
        field(d, "position_ned_m[1]") == "0.25" && field(d, "mode") == "0")
      setpoint = true;
    if (d.topic == "trustfly/disturbance/ground_effect_selection" && field(d, "model") == "1") selection = true;
    if (setpoint && d.topic == "trustfly/controller/status" && field(d, "external_reference_active") == "true")
      followed = true;
    if (selection && d.topic == "trustfly/disturbance/wrench" && field(d, "ground_effect_model") == "1")
      cheeseman = true;
  }
  EXPECT_TRUE(setpoint) << "the viewer's setpoint is not in the recording";
  EXPECT_TRUE(selection) << "the viewer's ground-effect selection is not in the recording";
  EXPECT_TRUE(followed) << "no controller status with the external reference active after the setpoint";
  EXPECT_TRUE(cheeseman) << "the disturbance service did not switch to Cheeseman-Bennett";

  // The stalled client: drops reported to it, counted by the viewer...
  const std::string stuck_out = read_file(s.dir / "stuck.out");
  EXPECT_NE(stuck_out.find("drop_status=true"), std::string::npos) << stuck_out;
  const std::string viewer_stats = read_file(s.dir / "viewer.json");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(viewer_stats, m, std::regex("\"messages_dropped\": ([0-9]+)"))) << viewer_stats;
  EXPECT_GT(std::stoull(m[1].str()), 0u) << viewer_stats;
  EXPECT_TRUE(std::regex_search(viewer_stats, m, std::regex("\"client_refused\": 1,"))) << viewer_stats;
  // ...and the flight lost nothing: the recording has every step of the true state and a
  // status per control step. (Whether a stalled client moves the flight's deadline figures
  // is a timing question, measured by bench/viewer/bench-viewer, not asserted here: missed
  // deadlines on a loaded 2-core machine are the machine's, with or without a viewer.)
  std::uint64_t statuses = 0, states = 0, last_step = 0;
  bool contiguous = true;
  for (const auto& d : recorded_messages) {
    if (d.topic == "trustfly/controller/status") ++statuses;
    if (d.topic == "trustfly/state/true") {
      const std::uint64_t step = std::stoull(field(d, "step"));
      if (states > 0 && step != last_step + 1) contiguous = false;
      last_step = step;
      ++states;
    }
  }
  EXPECT_GT(statuses, 3000u);
  EXPECT_TRUE(contiguous) << "the recorded true state skips steps";
}
