// `trustfly replay` against real processes: a three-service lockstep run recorded by one
// logger, replayed with --fast into a second logger, arrives complete (the same CDR
// bytes, source timestamps and per-topic order); --topics and --start-offset select what
// they say; --rate never runs faster than asked; --loop repeats with later source times
// and stops cleanly on SIGINT; the recorded measured states replayed into a fresh
// controller reproduce the recorded commands bit for bit (the pattern of the learner's
// weight-snapshot test); bad files and topics fail clearly.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>

#include "logger_harness.hpp"
#include "../support/shell_command.hpp"
#include "recorded_messages.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/qos_metadata.hpp"
#include "tf/dds/raw.hpp"
#include "tf/mcap/reader.hpp"
#include "tf/mcap/writer.hpp"

using namespace std::chrono_literals;
using tf::testing::binary_path;
using tf::testing::ByTopic;
using tf::testing::ChildProcess;
using tf::testing::logger_command;
using tf::testing::read_by_topic;
using tf::testing::run_shell;
using tf::testing::Recorded;
using tf::testing::source_path;
using tf::testing::temp_path;

namespace {

std::string trustfly() { return binary_path("services/trustfly/trustfly"); }

std::uint64_t json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << json;
    return 0;
  }
  return std::stoull(json.substr(at + key.size() + 4));
}

// The streams of a lockstep run; heartbeats are left out (the second logger publishes its own).
const char* kStreams = "trustfly/(state|actuator|disturbance|controller)/.*";

std::vector<std::string> service(const std::string& name, const std::string& core, std::uint32_t domain) {
  return tf::testing::service_command(name, core, source_path("configs/scenarios/hover.yaml"), domain, "1.0");
}

/// One lockstep run (hover, 1 s at 500 Hz), recorded once for every test of this file.
const std::filesystem::path& recording() {
  static const std::filesystem::path file = [] {
    const auto path = temp_path("replay-source.mcap");
    const auto domain = tf::testing::test_domain_id(31);
    tf::dds::Participant watcher({domain, {}});
    // A failure here fails the first test that asks for the recording (the later ones
    // then fail on the file).
    tf::testing::record_lockstep_run(watcher, {logger_command(path, domain), service("controller", "1", domain),
                                               service("disturbance", "0", domain), service("plant", "0", domain)});
    return path;
  }();
  return file;
}

/// Removes the shared recording when the tests are done.
class RemoveRecording : public ::testing::Environment {
 public:
  void TearDown() override { std::filesystem::remove(temp_path("replay-source.mcap")); }
};
const auto* const kRemoveRecording = ::testing::AddGlobalTestEnvironment(new RemoveRecording);

/// Replays `recording()` with `args` into a fresh logger on its own domain; returns what
/// that logger recorded and the replay's JSON summary.
struct Replayed {
  ByTopic messages;
  std::string summary;
};
Replayed replay_into_logger(const std::string& args, std::uint32_t domain_offset) {
  const auto domain = tf::testing::test_domain_id(domain_offset);
  const auto out = temp_path("replayed-" + std::to_string(domain_offset) + ".mcap");
  tf::dds::Participant watcher({domain, {}});
  ChildProcess logger(logger_command(out, domain, {"--stop-on", "", "--exclude", "trustfly/service/heartbeat"}));
  EXPECT_TRUE(tf::testing::wait_for_services(watcher, {"logger"}, trustfly_SERVICE_STATE_RUNNING, 60s));
  const auto r = run_shell(trustfly() + " --log-level warn replay " + recording().string() + " --domain " +
                     std::to_string(domain) + " --wait-for-readers 1 --wait-timeout 60 --json " + args);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  ::kill(logger.pid(), SIGTERM);
  EXPECT_EQ(logger.wait(30s), 0);
  Replayed result{read_by_topic(out), r.output};
  std::filesystem::remove(out);
  return result;
}

void expect_same_messages(const std::vector<Recorded>& want, const std::vector<Recorded>& got, const std::string& topic) {
  ASSERT_EQ(got.size(), want.size()) << topic;
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].publish_time_ns, want[i].publish_time_ns) << topic << " message " << i;
    EXPECT_EQ(got[i].cdr, want[i].cdr) << topic << " message " << i;
  }
}

/// A small file with the given channels (topic, schema name), one message each.
std::filesystem::path write_file(const std::string& name, const std::vector<std::pair<std::string, std::string>>& channels) {
  const auto path = temp_path(name);
  tf::mcap::Writer w(path);
  trustfly_ActuatorCommand command{};
  command.vehicle_id = 1;
  command.step = 7;
  const auto cdr = tf::dds::encode(command);
  std::uint64_t t = 1'000'000'000;
  for (const auto& [topic, schema] : channels) {
    const auto schema_id = w.add_schema(schema, "omgidl", {});
    const auto* row = tf::dds::find_topic_by_name(topic);
    const auto channel = w.add_channel(schema_id, topic, "cdr", row ? tf::dds::qos_metadata(*row) : tf::mcap::Metadata{});
    w.write_message(channel, t, t - 1000, cdr);
    t += 1'000'000;
  }
  w.close();
  return path;
}

}  // namespace

TEST(Replay, FastReplayIntoASecondLoggerArrivesComplete) {
  const ByTopic original = read_by_topic(recording());
  const auto replayed = replay_into_logger(std::string("--fast --topics '") + kStreams + "'", 32);
  std::uint64_t total = 0;
  for (const char* topic : {"trustfly/state/true", "trustfly/state/measured", "trustfly/actuator/command",
                            "trustfly/disturbance/wrench", "trustfly/controller/status"}) {
    ASSERT_TRUE(original.count(topic)) << topic;
    EXPECT_GE(original.at(topic).size(), 500u) << topic;  // 1 s at 500 Hz
    ASSERT_TRUE(replayed.messages.count(topic)) << topic << " missing from the second log";
    expect_same_messages(original.at(topic), replayed.messages.at(topic), topic);
    total += original.at(topic).size();
  }
  EXPECT_EQ(json_number(replayed.summary, "messages"), total) << replayed.summary;
  EXPECT_EQ(replayed.summary.find("\"without_readers\": [\"") , std::string::npos) << replayed.summary;
}

TEST(Replay, TopicsSelectsAndRateNeverRunsAhead) {
  const ByTopic original = read_by_topic(recording());
  const auto replayed = replay_into_logger("--topics trustfly/actuator/command --rate 10", 33);
  expect_same_messages(original.at("trustfly/actuator/command"), replayed.messages.at("trustfly/actuator/command"),
                       "trustfly/actuator/command");
  for (const auto& [topic, messages] : replayed.messages) {
    if (topic != "trustfly/actuator/command") {
      EXPECT_TRUE(messages.empty()) << topic << " was not selected";
    }
  }
  // Each message goes out no earlier than its recorded distance from the first / 10, so the
  // replay cannot cover log time faster than 10x (an upper bound: no wall-clock threshold).
  const auto at = replayed.summary.find("\"speed\": ");
  ASSERT_NE(at, std::string::npos) << replayed.summary;
  EXPECT_LE(std::stod(replayed.summary.substr(at + 9)), 10.0 * (1 + 1e-9)) << replayed.summary;
}

TEST(Replay, StartOffsetSkipsTheFirstSeconds) {
  const ByTopic original = read_by_topic(recording());
  // --start-offset counts from the file's first message (a heartbeat, before the run);
  // put the boundary in the middle of the streams' own time span.
  std::uint64_t file_first = UINT64_MAX, first = UINT64_MAX, last = 0;
  for (const auto& [topic, messages] : original) {
    for (const auto& m : messages) {
      file_first = std::min(file_first, m.log_time_ns);
      if (topic == "trustfly/service/heartbeat") continue;
      first = std::min(first, m.log_time_ns);
      last = std::max(last, m.log_time_ns);
    }
  }
  const double offset_s = static_cast<double>(first - file_first + (last - first) / 2) * 1e-9;
  char offset_text[64];
  std::snprintf(offset_text, sizeof offset_text, "%.17g", offset_s);
  const std::uint64_t boundary = file_first + static_cast<std::uint64_t>(std::stod(offset_text) * 1e9);
  const auto replayed = replay_into_logger(std::string("--fast --start-offset ") + offset_text + " --topics '" +
                                               kStreams + "'",
                                           34);
  std::uint64_t kept = 0, skipped = 0;
  for (const auto& [topic, messages] : original) {
    if (topic == "trustfly/service/heartbeat") continue;
    std::vector<Recorded> want;
    for (const auto& m : messages) {
      if (m.log_time_ns < boundary) {
        ++skipped;
        continue;
      }
      want.push_back(m);
      ++kept;
    }
    if (want.empty()) continue;
    ASSERT_TRUE(replayed.messages.count(topic)) << topic;
    expect_same_messages(want, replayed.messages.at(topic), topic);
  }
  EXPECT_GT(kept, 0u);
  EXPECT_GT(skipped, 0u);
}

TEST(Replay, AMissingFileIsNamed) {
  const auto r = run_shell(trustfly() + " replay /nonexistent/run.mcap --wait-for-readers 0 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("/nonexistent/run.mcap: cannot open"), std::string::npos) << r.output;
}

TEST(Replay, ATruncatedFileNamesTheOffset) {
  const auto cut = temp_path("truncated.mcap");
  const auto size = std::filesystem::file_size(recording());
  std::filesystem::copy_file(recording(), cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, size / 2);
  const auto r = run_shell(trustfly() + " replay " + cut.string() + " --wait-for-readers 0 2>&1");
  EXPECT_NE(r.exit_code, 0);
  // The indexed reader looks for the closing magic in the file's last 8 bytes.
  EXPECT_NE(r.output.find(cut.string() + ": offset " + std::to_string(size / 2 - 8) + ": "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("trustfly log recover"), std::string::npos) << r.output;
  std::filesystem::remove(cut);
}

TEST(Replay, AnEmptyFileSaysSo) {
  const auto empty = temp_path("empty.mcap");
  { std::ofstream touch(empty); }
  const auto r = run_shell(trustfly() + " replay " + empty.string() + " --wait-for-readers 0 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(empty.string() + ": offset 0: the file is empty"), std::string::npos) << r.output;
  std::filesystem::remove(empty);
}

TEST(Replay, AnUnknownTopicIsRefusedUnlessFilteredOut) {
  const auto file = write_file("unknown.mcap", {{"demo/unknown", "demo::Thing"},
                                                {"trustfly/actuator/command", "trustfly::ActuatorCommand"}});
  const auto refused = run_shell(trustfly() + " replay " + file.string() + " --wait-for-readers 0 2>&1");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find("channel 0 'demo/unknown' is not a trustfly topic"), std::string::npos)
      << refused.output;

  const auto skipped = run_shell(trustfly() + " replay " + file.string() +
                           " --topics 'trustfly/.*' --fast --wait-for-readers 0 --json --domain " +
                           std::to_string(tf::testing::test_domain_id(35)) + " 2>&1");
  EXPECT_EQ(skipped.exit_code, 0) << skipped.output;
  EXPECT_NE(skipped.output.find("skipping 'demo/unknown'"), std::string::npos) << skipped.output;
  EXPECT_EQ(json_number(skipped.output, "messages"), 1u) << skipped.output;
  std::filesystem::remove(file);
}

TEST(Replay, AWrongTypeIsRefused) {
  const auto file = write_file("wrong-type.mcap", {{"trustfly/actuator/command", "trustfly::VehicleState"}});
  const auto r = run_shell(trustfly() + " replay " + file.string() + " --wait-for-readers 0 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("has schema 'trustfly::VehicleState', but the topic's type is 'trustfly::ActuatorCommand'"),
            std::string::npos)
      << r.output;
  std::filesystem::remove(file);
}

TEST(Replay, RecordedStatesIntoAFreshControllerReproduceItsCommands) {
  const ByTopic original = read_by_topic(recording());
  const auto domain = tf::testing::test_domain_id(36);
  const auto out = temp_path("controller-replay.mcap");
  tf::dds::Participant watcher({domain, {}});
  // --mode lockstep: the logger gets the controller's first commands even if its reader
  // is matched after they were written (transient-local lockstep streams).
  ChildProcess logger(
      logger_command(out, domain, {"--stop-on", "", "--include", "trustfly/actuator/command", "--mode", "lockstep"}));
  ChildProcess controller(service("controller", "1", domain));
  ASSERT_TRUE(tf::testing::wait_for_services(watcher, {"logger"}, trustfly_SERVICE_STATE_RUNNING, 60s));
  ASSERT_TRUE(tf::testing::wait_for_services(watcher, {"controller"}, trustfly_SERVICE_STATE_READY, 60s));
  const auto r = run_shell(trustfly() + " --log-level warn replay " + recording().string() +
                     " --topics trustfly/state/measured --fast --wait-for-readers 1 --wait-timeout 60 --domain " +
                     std::to_string(domain));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(controller.wait(60s), 0) << "the controller did not answer every replayed state";
  ::kill(logger.pid(), SIGTERM);
  ASSERT_EQ(logger.wait(30s), 0);

  const auto& want = original.at("trustfly/actuator/command");
  const auto got = read_by_topic(out)["trustfly/actuator/command"];
  ASSERT_EQ(got.size(), want.size());
  // Equal bytes except source_wall_time_ns (payload bytes 24..31, after the 4-byte
  // encapsulation header): the wall clock of the controller's write.
  constexpr std::size_t kWallBegin = 4 + 24, kWallEnd = 4 + 32;
  for (std::size_t i = 0; i < want.size(); ++i) {
    ASSERT_EQ(got[i].cdr.size(), want[i].cdr.size()) << i;
    EXPECT_TRUE(std::equal(want[i].cdr.begin(), want[i].cdr.begin() + kWallBegin, got[i].cdr.begin())) << "command " << i;
    EXPECT_TRUE(std::equal(want[i].cdr.begin() + kWallEnd, want[i].cdr.end(), got[i].cdr.begin() + kWallEnd))
        << "command " << i;
  }
  std::filesystem::remove(out);
}

TEST(Replay, LoopRepeatsWithLaterSourceTimesAndStopsOnSigint) {
  const ByTopic original = read_by_topic(recording());
  const auto& want = original.at("trustfly/actuator/command");
  const std::uint64_t n = want.size();
  const auto domain = tf::testing::test_domain_id(37);
  const auto out = temp_path("loop.mcap");
  const auto summary = temp_path("loop.json");
  tf::dds::Participant participant({domain, {}});
  ChildProcess logger(logger_command(out, domain, {"--stop-on", "", "--include", "trustfly/actuator/command"}));
  ASSERT_TRUE(tf::testing::wait_for_services(participant, {"logger"}, trustfly_SERVICE_STATE_RUNNING, 60s));
  tf::dds::QosOverrides keep_all;
  keep_all.history_depth = 0;
  keep_all.deadline = std::chrono::nanoseconds(0);
  tf::dds::RawReader counter(participant, tf::dds::topic_spec("actuator_command"), keep_all);
  ChildProcess replay({"/bin/sh", "-c",
                       "exec " + trustfly() + " --log-level warn replay " + recording().string() +
                           " --topics trustfly/actuator/command --fast --loop --json --wait-for-readers 2 "
                           "--wait-timeout 60 --domain " + std::to_string(domain) + " > " + summary.string()});
  // Stop once two and a half passes have arrived (bounded).
  std::uint64_t seen = 0;
  const auto give_up = std::chrono::steady_clock::now() + 60s;
  while (seen < 5 * n / 2 && std::chrono::steady_clock::now() < give_up) {
    counter.wait(100ms);
    seen += counter.take_each([](const tf::dds::RawSample&) {}, 1u << 20);
  }
  ASSERT_GE(seen, 5 * n / 2);
  ::kill(replay.pid(), SIGINT);
  ASSERT_EQ(replay.wait(30s), 0) << "replay did not stop cleanly on SIGINT";
  ::kill(logger.pid(), SIGTERM);
  ASSERT_EQ(logger.wait(30s), 0);

  std::ifstream in(summary);
  const std::string json{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_NE(json.find("\"stopped_by_signal\": true"), std::string::npos) << json;
  EXPECT_GE(json_number(json, "loops"), 2u) << json;
  const auto got = read_by_topic(out)["trustfly/actuator/command"];
  ASSERT_GE(got.size(), 2 * n);
  EXPECT_LE(got.size(), json_number(json, "messages")) << json;
  // Pass p republishes message i with its source time moved on by p x (span + 1 ns).
  std::uint64_t lo = UINT64_MAX, hi = 0;
  for (const auto& m : want) {
    lo = std::min(lo, m.publish_time_ns);
    hi = std::max(hi, m.publish_time_ns);
  }
  for (std::size_t k = 0; k < got.size(); ++k) {
    const std::size_t pass = k / n, i = k % n;
    EXPECT_EQ(got[k].cdr, want[i].cdr) << "pass " << pass << " message " << i;
    EXPECT_EQ(got[k].publish_time_ns, want[i].publish_time_ns + pass * (hi - lo + 1)) << "pass " << pass << " message " << i;
    if (k > 0) {
      EXPECT_GE(got[k].publish_time_ns, got[k - 1].publish_time_ns) << k;
    }
  }
  std::filesystem::remove(out);
  std::filesystem::remove(summary);
}

// Acknowledgements only say a sample reached the reader's history; a keep-last-1 reader
// that takes slower than --fast sends loses most of them. --pace-topic makes the replay
// wait for the subscriber's own per-step output, so it sees every step, in order.
TEST(Replay, PaceTopicLetsAKeepLastOneSubscriberSeeEveryStep) {
  const ByTopic original = read_by_topic(recording());
  const auto& states = original.at("trustfly/state/measured");
  const auto domain = tf::testing::test_domain_id(38);
  tf::dds::Participant participant({domain, {}});
  tf::dds::QosOverrides last_one;
  last_one.history_depth = 1;
  last_one.deadline = std::chrono::nanoseconds(0);
  tf::dds::Reader<trustfly_VehicleState> reader(participant, tf::dds::topic_spec("state_measured"), last_one);
  tf::dds::QosOverrides keep_all;
  keep_all.history_depth = 0;
  keep_all.deadline = std::chrono::nanoseconds(0);
  tf::dds::Writer<trustfly_ActuatorCommand> answers(participant, tf::dds::topic_spec("actuator_command"), keep_all);
  ChildProcess replay({"/bin/sh", "-c",
                       "exec " + trustfly() + " --log-level warn replay " + recording().string() +
                           " --topics trustfly/state/measured --fast --pace-topic trustfly/actuator/command "
                           "--pace-lag 1 --wait-timeout 60 --domain " + std::to_string(domain)});
  // An answer written before the replay's pace reader is matched would be lost (volatile).
  ASSERT_TRUE(answers.wait_for_readers(1, 60s));
  std::vector<std::uint64_t> seen;
  const auto give_up = std::chrono::steady_clock::now() + 60s;
  while (seen.size() < states.size() && std::chrono::steady_clock::now() < give_up) {
    reader.wait(100ms);
    reader.take_each([&](const trustfly_VehicleState& s, const dds_sample_info_t&) {
      seen.push_back(s.step);
      trustfly_ActuatorCommand answer{};
      answer.vehicle_id = s.vehicle_id;
      answer.step = s.step;
      answers.write(answer);  // "processed step k": the replay may now send step k + 1
    });
  }
  ASSERT_EQ(replay.wait(30s), 0);
  ASSERT_EQ(seen.size(), states.size());
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], k);
}
