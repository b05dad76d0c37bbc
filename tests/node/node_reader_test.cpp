// A recording made by trustfly-logger, read by an independent implementation: Node.js
// with @mcap/core (indexed reader + CRC-checking stream reader) and
// @foxglove/omgidl-serialization decoding each message with the IDL stored in the file.
// Every decoded value must equal what this test published.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <sstream>

#include "../integration/logger_harness.hpp"
#include "decoded_lines.hpp"
#include "../support/shell_command.hpp"
#include "../support/keep_all_qos.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/mcap/reader.hpp"

using namespace std::chrono_literals;
using tf::testing::ChildProcess;
using tf::testing::Decoded;
using tf::testing::keep_all_no_deadline;
using tf::testing::binary_path;
using tf::testing::source_path;

namespace {

constexpr std::uint64_t kSamples = 25;

double number(const Decoded& d, const std::string& path) {
  const auto it = d.fields.find(path);
  if (it == d.fields.end()) {
    ADD_FAILURE() << d.topic << " #" << d.sequence << ": no field " << path;
    return 0.0;
  }
  return std::strtod(it->second.c_str(), nullptr);  // shortest round-trip text: exact
}

std::string text(const Decoded& d, const std::string& path) {
  const auto it = d.fields.find(path);
  return it == d.fields.end() ? "<missing " + path + ">" : it->second;
}

std::string idx(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i) + "]"; }

}  // namespace

TEST(NodeIndependentReader, DecodesEveryMessageWithTheStoredSchema) {
  const std::string node_dir = source_path("tests/node");
  ASSERT_TRUE(std::filesystem::exists(node_dir + "/node_modules/@mcap/core/package.json") &&
              std::filesystem::exists(node_dir + "/node_modules/@foxglove/omgidl-serialization/package.json"))
      << "tests/node/node_modules is missing: run scripts/install-node-deps (npm ci from package-lock.json)";
  ASSERT_EQ(std::system("node --version > /dev/null"), 0) << "node (Node.js 20) is not installed";

  const auto domain = tf::testing::test_domain_id(31);
  const auto file = tf::testing::temp_path("node.mcap");
  tf::dds::Participant participant({domain, {}});
  ChildProcess logger(tf::testing::logger_command(
      file, domain,
      {"--stop-on", "", "--include", "trustfly/(state/true|actuator/command|disturbance/wrench)"}));
  tf::dds::Writer<trustfly_VehicleState> states(participant, tf::dds::topic_spec("state_true"), keep_all_no_deadline());
  tf::dds::Writer<trustfly_ActuatorCommand> commands(participant, tf::dds::topic_spec("actuator_command"),
                                                    keep_all_no_deadline());
  tf::dds::Writer<trustfly_DisturbanceWrench> wrenches(participant, tf::dds::topic_spec("disturbance_wrench"),
                                                      keep_all_no_deadline());
  ASSERT_TRUE(states.wait_for_readers(1, 30s));
  ASSERT_TRUE(commands.wait_for_readers(1, 30s));
  ASSERT_TRUE(wrenches.wait_for_readers(1, 30s));

  std::mt19937_64 rng(424242);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  std::vector<trustfly_VehicleState> sent_states;
  std::vector<trustfly_ActuatorCommand> sent_commands;
  std::vector<std::vector<trustfly_WrenchComponent>> sent_components;
  const char* sources[] = {"wind_const", "dryden", "ground_effect", "force"};
  for (std::uint64_t k = 0; k < kSamples; ++k) {
    trustfly_VehicleState s{};
    s.vehicle_id = 3;
    s.step = k;
    s.sim_time_s = u(rng);
    s.source_wall_time_ns = static_cast<std::int64_t>(k) * 1'000'000 - 5;
    for (double& v : s.position_ned_m) v = u(rng);
    for (double& v : s.R_ned_from_body_rowmajor) v = u(rng) * 1e-300;  // subnormal-adjacent values too
    for (double& v : s.rotor_speed_radps) v = u(rng);
    s.mass_kg = u(rng);
    s.on_ground = (k % 2) == 1;
    states.write(s);
    sent_states.push_back(s);

    trustfly_ActuatorCommand c{};
    c.vehicle_id = 3;
    c.step = k;
    c.thrust_N = u(rng);
    for (double& v : c.rotor_speed_cmd_radps) v = u(rng);
    c.mode = static_cast<trustfly_ControlMode>(k % 5);
    std::snprintf(c.controller_id, sizeof c.controller_id, "ctrl-%llu", static_cast<unsigned long long>(k));
    commands.write(c);
    sent_commands.push_back(c);

    std::vector<trustfly_WrenchComponent> components(k % 5);
    for (std::size_t j = 0; j < components.size(); ++j) {
      std::snprintf(components[j].source, sizeof components[j].source, "%s", sources[j % 4]);
      for (double& v : components[j].force_ned_N) v = u(rng);
      for (double& v : components[j].torque_body_Nm) v = u(rng);
    }
    trustfly_DisturbanceWrench w{};
    w.vehicle_id = 3;
    w.step = k;
    w.thrust_ratio = u(rng);
    w.ground_effect_model = static_cast<trustfly_GroundEffectModel>(k % 3);
    w.components._length = w.components._maximum = static_cast<std::uint32_t>(components.size());
    w.components._buffer = components.data();
    w.components._release = false;
    wrenches.write(w);
    sent_components.push_back(components);
  }
  for (auto h : {states.handle(), commands.handle(), wrenches.handle()})
    ASSERT_EQ(dds_wait_for_acks(h, DDS_SECS(30)), DDS_RETCODE_OK);
  ::kill(logger.pid(), SIGTERM);
  ASSERT_EQ(logger.wait(30s), 0);

  const std::string command = "cd " + node_dir + " && node read_mcap.mjs " + file.string() + " 2>&1";
  const auto node = tf::testing::run_shell(command);
  const std::string& output = node.output;
  ASSERT_EQ(node.exit_code, 0) << output;
  std::string summary;
  const auto decoded = tf::testing::parse_decoded_lines(output, summary);
  EXPECT_EQ(summary, "SUMMARY messages=" + std::to_string(3 * kSamples) + " channels=3") << output.substr(0, 2000);

  std::map<std::string, std::vector<const Decoded*>> by_topic;
  for (const auto& d : decoded) by_topic[d.topic].push_back(&d);
  const auto& ds = by_topic["trustfly/state/true"];
  const auto& dc = by_topic["trustfly/actuator/command"];
  const auto& dw = by_topic["trustfly/disturbance/wrench"];
  ASSERT_EQ(ds.size(), kSamples);
  ASSERT_EQ(dc.size(), kSamples);
  ASSERT_EQ(dw.size(), kSamples);
  for (std::size_t k = 0; k < kSamples; ++k) {
    const Decoded& s = *ds[k];
    const trustfly_VehicleState& e = sent_states[k];
    EXPECT_EQ(s.sequence, k);
    EXPECT_EQ(text(s, "vehicle_id"), "3");
    EXPECT_EQ(text(s, "step"), std::to_string(k));
    EXPECT_EQ(text(s, "source_wall_time_ns"), std::to_string(e.source_wall_time_ns));
    EXPECT_EQ(number(s, "sim_time_s"), e.sim_time_s);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(number(s, idx("position_ned_m", i)), e.position_ned_m[i]);
    for (std::size_t i = 0; i < 9; ++i)
      EXPECT_EQ(number(s, idx("R_ned_from_body_rowmajor", i)), e.R_ned_from_body_rowmajor[i]);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(number(s, idx("rotor_speed_radps", i)), e.rotor_speed_radps[i]);
    EXPECT_EQ(number(s, "mass_kg"), e.mass_kg);
    EXPECT_EQ(text(s, "on_ground"), e.on_ground ? "true" : "false");

    const Decoded& c = *dc[k];
    const trustfly_ActuatorCommand& ec = sent_commands[k];
    EXPECT_EQ(number(c, "thrust_N"), ec.thrust_N);
    for (std::size_t i = 0; i < 4; ++i)
      EXPECT_EQ(number(c, idx("rotor_speed_cmd_radps", i)), ec.rotor_speed_cmd_radps[i]);
    EXPECT_EQ(text(c, "mode"), std::to_string(static_cast<int>(ec.mode)));
    EXPECT_EQ(text(c, "controller_id"), ec.controller_id);

    const Decoded& w = *dw[k];
    const auto& components = sent_components[k];
    EXPECT_EQ(text(w, "ground_effect_model"), std::to_string(k % 3));
    EXPECT_EQ(w.fields.count(idx("components", components.size()) + ".source"), 0u) << "too many components";
    for (std::size_t j = 0; j < components.size(); ++j) {
      const std::string base = idx("components", j);
      EXPECT_EQ(text(w, base + ".source"), components[j].source);
      for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(number(w, idx(base + ".force_ned_N", i)), components[j].force_ned_N[i]);
        EXPECT_EQ(number(w, idx(base + ".torque_body_Nm", i)), components[j].torque_body_Nm[i]);
      }
    }
  }
  std::filesystem::remove(file);
}

// The same reader on an embedded run's log (`trustfly sim --out`): every message of
// every topic, ESN weight sequences included, decodes from the stored IDL, and the
// values equal what our own codec reads from the same file.
TEST(NodeIndependentReader, ReadsASimOutLog) {
  const std::string node_dir = source_path("tests/node");
  ASSERT_TRUE(std::filesystem::exists(node_dir + "/node_modules/@mcap/core/package.json"))
      << "tests/node/node_modules is missing: run scripts/install-node-deps (npm ci from package-lock.json)";
  const auto dir = tf::testing::temp_path("simout");
  const std::string sim = binary_path("services/trustfly/trustfly") + " --log-level warn sim " +
                          source_path("configs/scenarios/thesis-5.6.3.yaml") +
                          " --controller esn --seeds 1 --duration 0.4 --out " + dir.string() + " > /dev/null";
  ASSERT_EQ(std::system(sim.c_str()), 0) << sim;
  const auto file = dir / "run.mcap";

  std::map<std::string, std::vector<std::vector<std::byte>>> ours;
  tf::mcap::Reader reader(file);
  reader.for_each_message([&](const tf::mcap::Channel& c, const tf::mcap::MessageView& m) {
    ours[c.topic].emplace_back(m.data.begin(), m.data.end());
  });
  std::size_t total = 0;
  for (const auto& [topic, messages] : ours) total += messages.size();

  const std::string command = "cd " + node_dir + " && node read_mcap.mjs " + file.string() + " 2>&1";
  const auto node = tf::testing::run_shell(command);
  const std::string& output = node.output;
  ASSERT_EQ(node.exit_code, 0) << output.substr(0, 2000);
  std::string summary;
  const auto decoded = tf::testing::parse_decoded_lines(output, summary);
  EXPECT_EQ(summary, "SUMMARY messages=" + std::to_string(total) + " channels=" + std::to_string(ours.size()));

  std::map<std::string, std::vector<const Decoded*>> by_topic;
  for (const auto& d : decoded) by_topic[d.topic].push_back(&d);
  ASSERT_EQ(by_topic["trustfly/state/true"].size(), ours["trustfly/state/true"].size());
  for (std::size_t k = 0; k < ours["trustfly/state/true"].size(); ++k) {
    const auto s = tf::dds::decode<trustfly_VehicleState>(ours["trustfly/state/true"][k]);
    const Decoded& d = *by_topic["trustfly/state/true"][k];
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(number(d, idx("position_ned_m", i)), s->position_ned_m[i]);
    EXPECT_EQ(number(d, "mass_kg"), s->mass_kg);
  }
  const auto& weights = ours["trustfly/learner/esn_weights"];
  ASSERT_FALSE(weights.empty());
  ASSERT_EQ(by_topic["trustfly/learner/esn_weights"].size(), weights.size());
  const auto w = tf::dds::decode<trustfly_EsnWeightSnapshot>(weights.back());
  const Decoded& dw = *by_topic["trustfly/learner/esn_weights"].back();
  EXPECT_EQ(text(dw, "version"), std::to_string(w->version));
  for (std::uint32_t i = 0; i < w->readout_weights_rowmajor._length; i += 37)
    EXPECT_EQ(number(dw, idx("readout_weights_rowmajor", i)), w->readout_weights_rowmajor._buffer[i]);
  std::filesystem::remove_all(dir);
}
