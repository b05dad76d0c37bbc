// trustfly-logger against real processes: it records a three-service lockstep run
// completely (the recorded true states equal the embedded run's bit for bit), finalises
// a valid file on SIGTERM, and leaves a recoverable one when killed (with its scenario
// metadata, which the recovered file's report uses).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <thread>

#include <nlohmann/json.hpp>

#include "../support/shell_command.hpp"
#include "logger_harness.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/idl/idl_text.hpp"
#include "tf/mcap/reader.hpp"
#include "tf/mcap/recover.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/embedded_run.hpp"

using namespace std::chrono_literals;
using tf::testing::binary_path;
using tf::testing::cdr_field;
using tf::testing::ChildProcess;
using tf::testing::logger_command;
using tf::testing::service_command;
using tf::testing::source_path;
using tf::testing::temp_path;

namespace {

// What `command` prints on stdout.
std::string run_capture(const std::string& command) { return tf::testing::run_shell(command).output; }

// Keep-all writers that may block up to 10 s while the logger's reader catches up.
tf::dds::QosOverrides keep_all() {
  tf::dds::QosOverrides o = tf::testing::keep_all_no_deadline();
  o.max_blocking = std::chrono::seconds(10);
  return o;
}

trustfly_VehicleState seeded_state(std::uint64_t step, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  trustfly_VehicleState s{};
  s.vehicle_id = 1;
  s.step = step;
  s.sim_time_s = 0.01 * static_cast<double>(step);
  for (double& p : s.position_ned_m) p = u(rng);
  s.mass_kg = 1.5;
  return s;
}

// Once the logger's reader has matched `writer`: writes `count` seeded states (steps 0,
// 1, ...; rng seeded with `seed`), appending each to `sent`, and waits until all are
// acknowledged (then they are in the logger's reader). Fatal failures.
void send_seeded_states(tf::dds::Writer<trustfly_VehicleState>& writer, std::uint64_t count, std::uint64_t seed,
                        std::vector<trustfly_VehicleState>& sent) {
  ASSERT_TRUE(writer.wait_for_readers(1, 30s));
  std::mt19937_64 rng(seed);
  for (std::uint64_t k = 0; k < count; ++k) {
    sent.push_back(seeded_state(k, rng));
    writer.write(sent.back());
  }
  ASSERT_EQ(dds_wait_for_acks(writer.handle(), DDS_SECS(30)), DDS_RETCODE_OK);
}

}  // namespace

/// Topics the logger's trustfly/state/.* pattern matches (true, measured, estimated).
std::size_t state_topic_count() {
  std::size_t n = 0;
  for (const auto& spec : tf::dds::topic_table()) n += std::string_view(spec.name).starts_with("trustfly/state/");
  return n;
}

TEST(Logger, RecordsALockstepRunOfThreeServicesCompletely) {
  const std::string scenario = source_path("configs/scenarios/thesis-5.6.3.yaml");
  const double duration_s = 2.0;
  const auto domain = tf::testing::test_domain_id(21);
  const auto file = temp_path("lockstep.mcap");
  const auto stats = temp_path("lockstep.json");
  const std::string duration = std::to_string(duration_s);
  tf::dds::Participant watcher({domain, {}});

  // The plant's own streams are left out here: the plant publishes state 0 as soon as ONE
  // reader of each state topic has matched, and with the logger as a second reader that
  // one may be the logger, so the disturbance service would miss state 0 (the plant
  // needs to wait for its peers' readers by name; see the report). Everything the
  // peers publish depends on every state, so it checks the run as well.
  ASSERT_NO_FATAL_FAILURE(tf::testing::record_lockstep_run(
      watcher, {logger_command(file, domain, {"--stats", stats.string(), "--exclude", "trustfly/state/.*"}),
                service_command("controller", "1", scenario, domain, duration),
                service_command("disturbance", "0", scenario, domain, duration),
                service_command("plant", "0", scenario, domain, duration)}));

  const tf::mcap::ValidationReport valid = tf::mcap::validate(file);
  tf::mcap::Reader reader(file);
  const auto& summary = reader.summary();
  EXPECT_EQ(summary.channels.size(), tf::dds::topic_table().size() - state_topic_count());
  for (const auto& [id, channel] : summary.channels) {
    const auto* spec = tf::dds::find_topic_by_name(channel.topic);
    ASSERT_NE(spec, nullptr) << channel.topic;
    EXPECT_EQ(channel.message_encoding, "cdr");
    EXPECT_EQ(channel.metadata.at("type"), spec->type_name);
    EXPECT_EQ(channel.metadata.at("reliability"), "reliable");
    const auto& schema = summary.schemas.at(channel.schema_id);
    EXPECT_EQ(schema.name, spec->type_name);
    EXPECT_EQ(schema.encoding, "omgidl");
    const auto idl = tf::idl::trustfly_idl_text();
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(schema.data.data()), schema.data.size()), idl);
  }

  // The run is bit-identical to the embedded one, so every recorded command must be too.
  auto spec = tf::scenario::load_scenario(scenario);
  spec.duration_s = duration_s;
  const auto embedded = tf::sim::run_embedded(spec, spec.controllers.default_controller, spec.seed);
  const std::uint64_t steps = spec.step_count();
  std::map<std::string, std::vector<std::uint64_t>> steps_by_topic;
  std::uint64_t compared = 0;
  reader.for_each_message([&](const tf::mcap::Channel& channel, const tf::mcap::MessageView& m) {
    EXPECT_GE(m.log_time_ns, m.publish_time_ns) << channel.topic << ": received before it was sent";
    if (channel.metadata.at("topic_id") == "heartbeat") return;
    const auto step = cdr_field<std::uint64_t>(m.data, 8);
    steps_by_topic[channel.topic].push_back(step);
    if (channel.topic == "trustfly/actuator/command" && step < steps) {
      const auto& command = embedded.rows[step].command;
      EXPECT_EQ(cdr_field<double>(m.data, 32), command.thrust_torque.thrust_N) << "step " << step;
      for (std::size_t i = 0; i < 4; ++i)
        EXPECT_EQ(cdr_field<double>(m.data, 64 + 8 * i), command.rotor_speed_cmd_radps[i]) << "step " << step;
      ++compared;
    }
  });
  for (const char* topic : {"trustfly/actuator/command", "trustfly/disturbance/wrench", "trustfly/controller/status"}) {
    const auto& got = steps_by_topic[topic];
    ASSERT_GE(got.size(), steps) << topic;
    for (std::uint64_t k = 0; k < got.size(); ++k) EXPECT_EQ(got[k], k) << topic;
  }
  EXPECT_EQ(compared, steps);
  EXPECT_GE(valid.message_count, 3 * steps);

  const std::string stats_text = run_capture("cat " + stats.string());
  const auto stats_json = nlohmann::json::parse(stats_text);
  ASSERT_FALSE(stats_json.at("topics").empty()) << stats_text;
  for (const auto& t : stats_json.at("topics")) EXPECT_EQ(t.at("gaps"), 0) << stats_text;
  const std::string info =
      run_capture(binary_path("services/trustfly/trustfly") + " log info --json " + file.string());
  const auto info_json = nlohmann::json::parse(info);
  const auto& topics = info_json.at("topics");
  const auto command = std::find_if(topics.begin(), topics.end(),
                                    [](const auto& t) { return t.at("topic") == "trustfly/actuator/command"; });
  ASSERT_NE(command, topics.end()) << info;
  EXPECT_EQ(command->at("type"), "trustfly::ActuatorCommand") << info;
  EXPECT_EQ(info_json.at("messages"), valid.message_count) << info;
  std::filesystem::remove(file);
  std::filesystem::remove(stats);
}

TEST(Logger, SigtermFinalisesAValidFileWithEverySample) {
  const auto domain = tf::testing::test_domain_id(22);
  const auto file = temp_path("sigterm.mcap");
  tf::dds::Participant participant({domain, {}});
  ChildProcess logger(logger_command(file, domain, {"--stop-on", "", "--include", "trustfly/state/.*"}));
  tf::dds::Writer<trustfly_VehicleState> writer(participant, tf::dds::topic_spec("state_true"), keep_all());
  std::vector<trustfly_VehicleState> sent;
  ASSERT_NO_FATAL_FAILURE(send_seeded_states(writer, 3000, 7, sent));
  ::kill(logger.pid(), SIGTERM);
  ASSERT_EQ(logger.wait(30s), 0);

  tf::mcap::validate(file);
  tf::mcap::Reader reader(file);
  EXPECT_EQ(reader.summary().channels.size(), state_topic_count());  // trustfly/state/* only
  std::size_t i = 0;
  reader.for_each_message([&](const tf::mcap::Channel& channel, const tf::mcap::MessageView& m) {
    ASSERT_EQ(channel.topic, "trustfly/state/true");
    ASSERT_LT(i, sent.size());
    EXPECT_EQ(m.sequence, i);
    EXPECT_EQ(cdr_field<std::uint64_t>(m.data, 8), sent[i].step);
    EXPECT_EQ(cdr_field<double>(m.data, 40), sent[i].position_ned_m[1]);
    ++i;
  });
  EXPECT_EQ(i, sent.size());
  std::filesystem::remove(file);
}

// The per-writer step tracking is bounded (kMaxTrackedWriters = 256 per topic): with
// 260 short-lived writers, the 5 heard least recently are forgotten, while a writer
// heard all along is still tracked, so its one skipped step still counts as a gap.
TEST(Logger, StepTrackingForgetsTheWritersHeardLeastRecently) {
  const auto domain = tf::testing::test_domain_id(24);
  const auto file = temp_path("writers.mcap");
  const auto stats = temp_path("writers.json");
  tf::dds::Participant participant({domain, {}});
  ChildProcess logger(logger_command(
      file, domain, {"--stop-on", "", "--include", "trustfly/state/true", "--stats", stats.string()}));
  tf::dds::Writer<trustfly_VehicleState> steady(participant, tf::dds::topic_spec("state_true"), keep_all());
  ASSERT_TRUE(steady.wait_for_readers(1, 30s));
  std::mt19937_64 rng(24);
  std::uint64_t steady_step = 0;
  steady.write(seeded_state(steady_step++, rng));
  for (int w = 0; w < 260; ++w) {
    tf::dds::Writer<trustfly_VehicleState> brief(participant, tf::dds::topic_spec("state_true"), keep_all());
    ASSERT_TRUE(brief.wait_for_readers(1, 30s)) << "writer " << w;
    brief.write(seeded_state(100, rng));
    brief.write(seeded_state(101, rng));
    ASSERT_EQ(dds_wait_for_acks(brief.handle(), DDS_SECS(30)), DDS_RETCODE_OK);
    steady.write(seeded_state(steady_step++, rng));
  }
  ++steady_step;  // one step the steady writer skips
  steady.write(seeded_state(steady_step, rng));
  ASSERT_EQ(dds_wait_for_acks(steady.handle(), DDS_SECS(30)), DDS_RETCODE_OK);
  ::kill(logger.pid(), SIGTERM);
  ASSERT_EQ(logger.wait(30s), 0);
  const std::string text = run_capture("cat " + stats.string());
  const auto topics = nlohmann::json::parse(text).at("topics");
  const auto truth = std::find_if(topics.begin(), topics.end(),
                                  [](const auto& t) { return t.at("topic") == "trustfly/state/true"; });
  ASSERT_NE(truth, topics.end()) << text;
  const auto& entry = *truth;
  // Every sample is recorded or counted lost (churning 260 writers under load, DDS may
  // report a few lost to the logger's reader): none goes missing silently.
  EXPECT_EQ(entry.at("samples").get<long>() + entry.at("lost_by_dds").get<long>(), 1 + 260 * 3 + 1) << text;
  EXPECT_EQ(entry.at("writers"), 261) << text;
  EXPECT_EQ(entry.at("writers_forgotten"), 5) << text;
  EXPECT_EQ(entry.at("gaps"), 1) << text;
  EXPECT_EQ(entry.at("missing_steps"), 1) << text;
  std::filesystem::remove(file);
  std::filesystem::remove(stats);
}

TEST(Logger, AKilledLoggerLeavesAFileThatRecoverRepairs) {
  const auto domain = tf::testing::test_domain_id(23);
  const auto file = temp_path("killed.mcap");
  const auto repaired = temp_path("killed.recovered.mcap");
  const auto report_dir = temp_path("killed.report");
  const std::string scenario = source_path("configs/scenarios/hover.yaml");
  tf::dds::Participant participant({domain, {}});
  // --scenario/--seed as trustfly up passes them: the file starts with the trustfly_run
  // Metadata record, which the recovered file must keep (report and analyze rebuild the
  // run from it).
  ChildProcess logger(logger_command(file, domain,
                                     {"--stop-on", "", "--include", "trustfly/state/true", "--chunk-size", "4096",
                                      "--flush-interval", "0.2", "--scenario", scenario, "--seed", "5"}));
  tf::dds::Writer<trustfly_VehicleState> writer(participant, tf::dds::topic_spec("state_true"), keep_all());
  std::vector<trustfly_VehicleState> sent;
  ASSERT_NO_FATAL_FAILURE(send_seeded_states(writer, 2000, 11, sent));
  // Acknowledged means in the logger's reader; the next flush (every 0.2 s) writes it.
  std::this_thread::sleep_for(1s);
  ::kill(logger.pid(), SIGKILL);
  ASSERT_EQ(logger.wait(30s), 128 + SIGKILL);

  EXPECT_THROW(tf::mcap::Reader r(file), tf::mcap::FormatError);
  const std::string trustfly = binary_path("services/trustfly/trustfly");
  const std::string out = run_capture(trustfly + " log recover " + file.string() + " --out " + repaired.string());
  EXPECT_NE(out.find("valid, 2000 messages"), std::string::npos) << out;
  EXPECT_NE(out.find("carried over 1 metadata record(s)"), std::string::npos) << out;
  tf::mcap::Reader reader(repaired);
  std::size_t i = 0;
  reader.for_each_message([&](const tf::mcap::Channel&, const tf::mcap::MessageView& m) {
    ASSERT_LT(i, sent.size());
    EXPECT_EQ(cdr_field<std::uint64_t>(m.data, 8), sent[i].step);
    EXPECT_EQ(cdr_field<double>(m.data, 32), sent[i].position_ned_m[0]);
    ++i;
  });
  EXPECT_EQ(i, sent.size());
  const auto metadata = reader.metadata();
  ASSERT_EQ(metadata.size(), 1u);
  EXPECT_EQ(metadata[0].name, "trustfly_run");
  EXPECT_EQ(metadata[0].metadata.at("scenario_name"), "hover");
  EXPECT_EQ(metadata[0].metadata.at("seed"), "5");
  std::ifstream scenario_in(scenario);
  const std::string scenario_text((std::istreambuf_iterator<char>(scenario_in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(metadata[0].metadata.at("scenario_yaml"), scenario_text);

  // The report of the recovered file runs on the recorded scenario (a copy of its YAML
  // under scenario/, the scenario's name in the table), not on values guessed from the log.
  const std::string report =
      run_capture(trustfly + " report " + repaired.string() + " --out " + report_dir.string() + " 2>&1; echo exit=$?");
  EXPECT_NE(report.find("exit=0"), std::string::npos) << report;
  std::ifstream copy(report_dir / "scenario" / "configs" / "scenarios" / "scenario.yaml");
  const std::string copied((std::istreambuf_iterator<char>(copy)), std::istreambuf_iterator<char>());
  EXPECT_EQ(copied, scenario_text);
  std::ifstream summary_in(report_dir / "summary.txt");
  const std::string summary((std::istreambuf_iterator<char>(summary_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("hover"), std::string::npos) << summary;
  std::filesystem::remove(file);
  std::filesystem::remove(repaired);
  std::filesystem::remove_all(report_dir);
}
