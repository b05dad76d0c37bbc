// `trustfly replay FILE [--topics REGEX] [--vehicle N[,M]] [--rate X | --fast] [--loop]
// [--start-offset S]`: republishes a log written by trustfly-logger on the live topics,
// each with the QoS its channel metadata records, in log-time order and with the recorded
// source timestamps (so readers ordering by source timestamp see the original order);
// --vehicle keeps only those vehicles' samples of a fleet's log. docs/replay.md.
#include <cstdio>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "replay_plan.hpp"
#include "replay_player.hpp"
#include "tf/core/json_text.hpp"
#include "tf/dds/participant.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/mcap/reader.hpp"
#include "tf/service/security_options.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/service/cli_checks.hpp"

namespace tf::cli {
namespace {

struct ReplayOptions {
  std::string file;
  std::string topics;
  PlayerOptions player;
  std::uint32_t domain_id = 0;
  std::string dds_config;
  service::SecurityOptions security;
  bool json = false;
};

std::string mode_text(const PlayerOptions& o) {
  if (o.fast) return "fast";
  char text[32];
  std::snprintf(text, sizeof text, "%gx", o.rate);
  return text;
}

void print_summary(const ReplayOptions& o, const ReplayResult& r, const std::vector<std::string>& without_readers) {
  const double per_s = r.wall_s > 0 ? static_cast<double>(r.messages) / r.wall_s : 0.0;
  const double mb_per_s = r.wall_s > 0 ? static_cast<double>(r.bytes) / r.wall_s / 1e6 : 0.0;
  const double speed = r.wall_s > 0 ? r.log_span_s / r.wall_s : 0.0;
  std::ostringstream out;
  if (o.json) {
    core::Json topics = core::Json::array();
    for (const auto& t : r.topics)
      topics.push_back({{"topic", t.topic}, {"messages", t.messages}, {"bytes", t.bytes}, {"readers", t.readers}});
    out << core::json_text({{"file", o.file},
                            {"mode", mode_text(o.player)},
                            {"messages", r.messages},
                            {"bytes", r.bytes},
                            {"wall_s", r.wall_s},
                            {"log_span_s", r.log_span_s},
                            {"loops", r.loops},
                            {"messages_per_s", per_s},
                            {"mb_per_s", mb_per_s},
                            {"speed", speed},
                            {"stopped_by_signal", r.stopped},
                            {"vehicles", o.player.vehicles},
                            {"other_vehicles_skipped", r.other_vehicles_skipped},
                            {"topics", std::move(topics)},
                            {"without_readers", without_readers}});
  } else {
    char line[512];
    std::snprintf(line, sizeof line, "%-46s %10s %12s %8s\n", "TOPIC", "MESSAGES", "BYTES", "READERS");
    out << line;
    for (const auto& t : r.topics) {
      std::snprintf(line, sizeof line, "%-46s %10llu %12llu %8u\n", t.topic.c_str(),
                    static_cast<unsigned long long>(t.messages), static_cast<unsigned long long>(t.bytes), t.readers);
      out << line;
    }
    std::snprintf(line, sizeof line,
                  "replayed %llu messages (%.2f MB) in %.3f s (%s): %.0f messages/s, %.2f MB/s, %.2fx recorded time "
                  "(%.3f s of log time, %u pass(es))%s\n",
                  static_cast<unsigned long long>(r.messages), static_cast<double>(r.bytes) / 1e6, r.wall_s,
                  mode_text(o.player).c_str(), per_s, mb_per_s, speed, r.log_span_s, r.loops,
                  r.stopped ? "; stopped by signal" : "");
    out << line;
    if (!o.player.vehicles.empty()) {
      std::string ids;
      for (const auto id : o.player.vehicles) ids += (ids.empty() ? "" : ",") + std::to_string(id);
      std::snprintf(line, sizeof line, "vehicles %s only: %llu sample(s) of other vehicles left out\n", ids.c_str(),
                    static_cast<unsigned long long>(r.other_vehicles_skipped));
      out << line;
    }
  }
  std::fputs(out.str().c_str(), stdout);
  std::fflush(stdout);
}

int replay(const ReplayOptions& o) {
  o.player.validate();  // option errors before any file error
  service::install_stop_handlers();
  const auto stop_requested = [] { return service::stop_requested(); };
  const mcap::Reader reader(o.file);
  const ReplayPlan plan = plan_replay(reader.summary(), o.file, o.topics);
  for (const auto& topic : plan.filtered_out) {
    if (dds::find_topic_by_name(topic) == nullptr) {
      spdlog::warn("skipping '{}': not a trustfly topic, left out by --topics", topic);
    } else {
      spdlog::info("skipping '{}': not selected by --topics", topic);
    }
  }
  check_vehicles_present(reader, plan, o.file, o.player.vehicles);
  const double span_s = static_cast<double>(plan.log_end_ns - plan.log_start_ns) * 1e-9;
  if (reader.summary().statistics && o.player.start_offset_s > span_s)
    throw std::invalid_argument("--start-offset " + std::to_string(o.player.start_offset_s) + " s is past the end of " +
                                o.file + " (" + std::to_string(span_s) + " s of log time)");

  dds::ParticipantOptions participant_options{o.domain_id, o.dds_config};
  participant_options.security = service::security_files(o.security, o.domain_id);
  dds::Participant participant(participant_options);
  Player player(participant, plan, o.player);
  const auto without_readers = player.wait_for_readers(stop_requested);
  for (const auto& topic : without_readers)
    spdlog::warn("'{}' has fewer than {} matched reader(s) after {} s; its samples may reach no one", topic,
                 o.player.wait_for_readers, o.player.wait_timeout_s);
  spdlog::info("replaying {} channel(s) of {} ({}, DDS domain {})", plan.channels.size(), o.file,
               mode_text(o.player), o.domain_id);
  const ReplayResult result = player.run(reader, stop_requested);
  print_summary(o, result, without_readers);
  return 0;
}

}  // namespace

void register_replay(CLI::App& app, Action& action) {
  auto o = std::make_shared<ReplayOptions>();
  auto* cmd = app.add_subcommand("replay", "republish a recorded MCAP log on the live topics with its recorded QoS");
  cmd->add_option("file", o->file, "MCAP file written by trustfly-logger")->required();
  cmd->add_option("--topics", o->topics, "replay only topics whose whole name matches this regex (ECMAScript)");
  cmd->add_option("--vehicle", o->player.vehicles,
                  "replay only these vehicles' samples (N or N,M,...: by each sample's vehicle_id key)")
      ->delimiter(',');
  cmd->add_option("--rate", o->player.rate, "playback speed, x recorded time")->capture_default_str();
  cmd->add_flag("--fast", o->player.fast,
                "as fast as reliable delivery allows (keep-all writers block while the readers' acknowledgements lag)");
  cmd->add_flag("--loop", o->player.loop, "start over at the end until SIGINT/SIGTERM (source times move on)");
  cmd->add_option("--start-offset", o->player.start_offset_s, "skip the first S seconds of log time")
      ->capture_default_str();
  cmd->add_option("--wait-for-readers", o->player.wait_for_readers,
                  "readers each replayed topic should have before starting (0: do not wait)")
      ->capture_default_str();
  cmd->add_option("--wait-timeout", o->player.wait_timeout_s, "how long to wait for those readers, s")
      ->capture_default_str();
  cmd->add_option("--batch", o->player.batch,
                  "--fast: also wait for every acknowledgement after each N messages (0: only the writers' flow control)")
      ->capture_default_str();
  cmd->add_option("--ack-timeout", o->player.ack_timeout_s,
                  "longest wait for the readers' acknowledgements (or a blocked write), s")
      ->capture_default_str();
  cmd->add_option("--pace-topic", o->player.pace_topic,
                  "pace by the subscriber's progress: send step s only after this topic delivered step s - --pace-lag");
  cmd->add_option("--pace-lag", o->player.pace_lag, "steps the replay may run ahead of --pace-topic")
      ->capture_default_str();
  cmd->add_option("--domain", o->domain_id, "DDS domain id")->check(service::dds_domain_id())->capture_default_str();
  cmd->add_option("--dds-config", o->dds_config,
                  "Cyclone DDS configuration (XML or file:// URI); default: $CYCLONEDDS_URI or built-in loopback");
  service::add_security_options(*cmd, o->security, "replay");
  cmd->add_flag("--json", o->json, "print the summary as one JSON object");
  cmd->callback([&action, o] { action = [o] { return replay(*o); }; });
}

}  // namespace tf::cli
