// trustfly-logger: records every selected trustfly topic as raw CDR into an indexed MCAP
// file that Foxglove, @mcap/core and `trustfly log` open. SIGINT/SIGTERM, --max-duration,
// or the end of the run (the --stop-on service's heartbeat turning FINISHED, after
// --linger seconds for the last samples) finalise the file; a crash leaves complete
// chunks that `trustfly log recover` turns into a valid file.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include <spdlog/spdlog.h>

#include "recorder.hpp"
#include "run_end.hpp"
#include "status_report.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/service/run_log.hpp"
#include "tf/service/security_options.hpp"
#include "tf/service/service_runtime.hpp"
#include "topic_filter.hpp"
#include "tf/service/cli_checks.hpp"

namespace {

using namespace tf;
using Clock = std::chrono::steady_clock;

struct LoggerOptions {
  std::string out;
  std::uint32_t domain_id = 0;
  std::string dds_config;
  service::SecurityOptions security;
  std::string log_level = "info";
  std::string include;
  std::string exclude;
  std::uint64_t chunk_size_bytes = 1u << 20;
  double flush_interval_s = 1.0;
  logger::RunEndRules end;
  std::string stats_path;
  logger::StatusOptions status;
  std::uint32_t vehicle_id = 0;
  // Set by `trustfly up` like for every service (deploy/README.md): the run's scenario
  // goes into the file as the "trustfly_run" metadata record (what `trustfly report`
  // and `trustfly analyze` rebuild the run from), and lockstep selects the late-joiner
  // readers; seed and duration only describe the run, the peer timeout is not used.
  std::string scenario;
  std::string mode;  // lockstep | realtime | "" (not told: volatile readers)
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  double peer_timeout_s = 0.0;
  std::string controller;  // recorded in the metadata (default: the scenario's)
};

/// --out, or <$TRUSTFLY_RUN_DIR>/run.mcap under `trustfly up` (which sets the variable
/// to its run directory).
std::string output_path(const LoggerOptions& o) {
  if (!o.out.empty()) return o.out;
  const char* run_dir = std::getenv("TRUSTFLY_RUN_DIR");
  if (run_dir == nullptr || *run_dir == '\0')
    throw std::invalid_argument("--out: expected the MCAP file to write (or TRUSTFLY_RUN_DIR, set by trustfly up)");
  return (std::filesystem::path(run_dir) / "run.mcap").string();
}

int run(LoggerOptions o) {
  o.out = output_path(o);
  if (const auto dir = std::filesystem::path(o.out).parent_path(); !dir.empty()) std::filesystem::create_directories(dir);
  logger::RecorderOptions ro;
  ro.out = o.out;
  ro.lockstep = o.mode == "lockstep";
  if (!o.scenario.empty()) {
    sim::ScenarioSpec spec = scenario::load_scenario(o.scenario);
    if (o.duration_s) spec.duration_s = *o.duration_s;
    const std::string controller = o.controller.empty() ? spec.controllers.default_controller : o.controller;
    const service::RunDescription run = service::describe_run(o.scenario, spec, controller, o.seed.value_or(spec.seed));
    ro.metadata.emplace_back(service::kRunMetadataName, service::to_metadata(run));
  }
  ro.chunk_size_bytes = o.chunk_size_bytes;
  ro.flush_interval_s = o.flush_interval_s;
  ro.topics = logger::select_topics(o.include, o.exclude);

  logger::RunEnd run_end(o.end, Clock::now(), core::wall_time_ns());
  ro.on_heartbeat = [&](const dds::HeartbeatPeek& beat) { run_end.on_heartbeat(beat, Clock::now()); };

  dds::ParticipantOptions participant_options{o.domain_id, o.dds_config};
  participant_options.security = service::security_files(o.security, o.domain_id);
  dds::Participant participant(participant_options);
  service::Heartbeat heartbeat(participant, "logger", o.vehicle_id);
  logger::Recorder recorder(participant, ro);
  spdlog::info("recording {} topic(s) to {} (DDS domain {}, {}; chunks of {} bytes)", ro.topics.size(), o.out,
               o.domain_id, dds::describe_config_choice(participant_options), o.chunk_size_bytes);
  heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, "recording to " + o.out);

  const auto started = Clock::now();
  logger::StatusReport status(recorder, heartbeat, o.status, started);
  std::string stop_reason;
  while (stop_reason.empty()) {
    const std::size_t n = recorder.poll(std::chrono::milliseconds(100));
    const auto now = Clock::now();
    stop_reason = run_end.stop_reason(now, n, service::stop_requested());
    status.tick(now);
  }
  heartbeat.set_state(trustfly_SERVICE_STATE_STOPPING, stop_reason);
  recorder.finish();
  const double wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  status.log_summary(stop_reason, wall_s);
  if (!o.stats_path.empty()) std::ofstream(o.stats_path) << logger::stats_json(recorder, stop_reason, wall_s);
  heartbeat.set_state(trustfly_SERVICE_STATE_FINISHED, stop_reason);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-logger: record trustfly topics as raw CDR into an indexed MCAP file", "trustfly-logger"};
  LoggerOptions o;
  app.add_option("--out", o.out,
                 "MCAP file to write (replaced if it exists); default under trustfly up: $TRUSTFLY_RUN_DIR/run.mcap");
  app.add_option("--domain", o.domain_id, "DDS domain id")->check(tf::service::dds_domain_id())->capture_default_str();
  app.add_option("--dds-config", o.dds_config,
                 "Cyclone DDS configuration (XML or file:// URI); default: $CYCLONEDDS_URI or built-in loopback");
  tf::service::add_security_options(app, o.security, "logger");
  app.add_option("--log-level", o.log_level, "log level: " + tf::core::log_level_names())->capture_default_str();
  app.add_option("--include", o.include, "record only topics whose name matches this regex (default: all)");
  app.add_option("--exclude", o.exclude, "skip topics whose name matches this regex");
  app.add_option("--chunk-size", o.chunk_size_bytes, "MCAP chunk size, bytes (memory use is about one chunk)")
      ->capture_default_str();
  app.add_option("--flush-interval", o.flush_interval_s, "write the open chunk at least this often, s")
      ->capture_default_str();
  logger::add_run_end_options(app, o.end);
  app.add_option("--stats", o.stats_path, "write per-topic counts, gaps, losses and peak RSS as JSON to this file");
  logger::add_status_options(app, o.status);
  app.add_option("--vehicle-id", o.vehicle_id, "vehicle id of the logger's own heartbeat")->capture_default_str();
  app.add_option("--scenario", o.scenario, "the run's scenario file: recorded as the metadata record trustfly_run");
  app.add_option("--mode", o.mode, "lockstep: also record the first steps of streams matched late")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--seed", o.seed, "the run's seed (metadata; default: the scenario's)")
      ->check(tf::service::unsigned_integer());
  app.add_option("--duration", o.duration_s, "the run's duration override, s (metadata)");
  app.add_option("--peer-timeout", o.peer_timeout_s, "accepted from trustfly up; the logger waits for nobody");
  app.add_option("--controller", o.controller, "the controller flown, for the metadata (default: the scenario's)");
  CLI11_PARSE(app, argc, argv);
  tf::core::init_logging("logger", o.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("logger", [&] { return run(o); });
}
