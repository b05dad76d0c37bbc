// trustfly-logger: records every selected trustfly topic as raw CDR into an indexed MCAP
// file that Foxglove, @mcap/core and `trustfly log` open. SIGINT/SIGTERM, --max-duration,
// or the end of the run (the --stop-on service's heartbeat turning FINISHED, after
// --linger seconds for the last samples) finalise the file; a crash leaves complete
// chunks that `trustfly log recover` turns into a valid file.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "tf/core/wall_clock.hpp"
#include "recorder.hpp"
#include "tf/core/json_text.hpp"
#include "tf/core/logging.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/service/run_log.hpp"
#include "tf/service/service_runtime.hpp"
#include "topic_filter.hpp"
#include "tf/service/security_options.hpp"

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
  std::string stop_on = "plant";
  std::uint32_t stop_count = 1;  ///< a fleet: that many vehicles' --stop-on services must finish
  double linger_s = 0.5;
  double max_duration_s = 0.0;
  std::string stats_path;
  double status_interval_s = 5.0;
  double trim_interval_s = 60.0;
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

std::string stats_json(const logger::Recorder& recorder, const std::string& stop_reason, double wall_s) {
  const auto memory = logger::memory_use();
  core::Json topics = core::Json::array();
  for (const auto& [spec, c] : recorder.counters())
    topics.push_back({{"topic", spec->name},
                      {"samples", c.samples},
                      {"bytes", c.bytes},
                      {"writers", c.writers_seen},
                      {"gaps", c.gaps},
                      {"missing_steps", c.missing_steps},
                      {"lost_by_dds", c.lost_by_dds},
                      {"writers_forgotten", c.writers_forgotten}});
  return core::json_text({{"file", recorder.writer().path().string()},
                          {"stop_reason", stop_reason},
                          {"wall_s", wall_s},
                          {"samples", recorder.total_samples()},
                          {"file_bytes", recorder.writer().bytes_written()},
                          {"peak_rss_bytes", memory.peak_rss_bytes},
                          {"rss_bytes", memory.rss_bytes},
                          {"rss_anon_bytes", memory.rss_anon_bytes},
                          {"rss_file_bytes", memory.rss_file_bytes},
                          {"heap_in_use_bytes", memory.heap_in_use_bytes},
                          {"heap_free_bytes", memory.heap_free_bytes},
                          {"chunk_index_spill_bytes", recorder.writer().chunk_index_bytes()},
                          {"topics", std::move(topics)}});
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

  // The run ends when the watched service reports FINISHED after having been seen in
  // another state, or with a beat sent after the logger started (a FINISHED left over
  // from an earlier run, served by the transient-local history, does not count; a run
  // so short that it finished before the logger discovered it still does).
  std::map<std::int32_t, bool> seen_working;  // pid -> seen a state other than FINISHED
  std::set<std::uint32_t> vehicles_finished;  // a fleet's vehicles whose --stop-on service finished
  // Bounded: heartbeats under the watched name with ever new pids must not grow it.
  constexpr std::size_t kMaxWatchedPids = 256;
  std::uint64_t watched_refused = 0;
  std::optional<Clock::time_point> finished_at;
  const std::int64_t started_wall_ns = core::wall_time_ns();
  ro.on_heartbeat = [&](const logger::HeartbeatPeek& beat) {
    if (o.stop_on.empty() || beat.service_name != o.stop_on) return;
    if (seen_working.size() >= kMaxWatchedPids && !seen_working.contains(beat.pid)) {
      if (watched_refused++ == 0)
        spdlog::warn("heartbeats of '{}' from more than {} pids: the others are ignored", o.stop_on, kMaxWatchedPids);
      return;
    }
    if (beat.state != trustfly_SERVICE_STATE_FINISHED) {
      seen_working[beat.pid] = true;
    } else if ((seen_working[beat.pid] || beat.source_wall_time_ns >= started_wall_ns) && !finished_at &&
               vehicles_finished.insert(beat.vehicle_id).second && vehicles_finished.size() >= o.stop_count) {
      finished_at = Clock::now();
      spdlog::info("{} (pid {}) finished; recording {} s more", beat.service_name, beat.pid, o.linger_s);
    }
  };

  dds::ParticipantOptions participant_options{o.domain_id, o.dds_config};
  participant_options.security = service::security_files(o.security, o.domain_id);
  dds::Participant participant(participant_options);
  service::Heartbeat heartbeat(participant, "logger", o.vehicle_id);
  logger::Recorder recorder(participant, ro);
  spdlog::info("recording {} topic(s) to {} (DDS domain {}, {}; chunks of {} bytes)", ro.topics.size(), o.out,
               o.domain_id, dds::describe_config_choice(participant_options), o.chunk_size_bytes);
  heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, "recording to " + o.out);

  const auto started = Clock::now();
  auto last_status = started;
  auto last_trim = started;
  std::int64_t trimmed_bytes = 0;  // RSS returned by malloc_trim since the last status line
  std::string stop_reason;
  while (stop_reason.empty()) {
    const std::size_t n = recorder.poll(std::chrono::milliseconds(100));
    const auto now = Clock::now();
    if (service::stop_requested()) stop_reason = "signal";
    if (finished_at) {
      const double since = std::chrono::duration<double>(now - *finished_at).count();
      // Quiet (a 100 ms wait brought nothing) after the linger, or a hard stop at 10x.
      if ((since >= o.linger_s && n == 0) || since >= 10.0 * o.linger_s) stop_reason = o.stop_on + " finished";
    }
    if (o.max_duration_s > 0 && std::chrono::duration<double>(now - started).count() >= o.max_duration_s)
      stop_reason = "max duration";
    // Freed heap pages go back to the system now and then, so that fragmentation (the
    // chunk buffers, Cyclone's sample buffers) does not read as growth.
    if (o.trim_interval_s > 0 && std::chrono::duration<double>(now - last_trim).count() >= o.trim_interval_s) {
      last_trim = now;
      trimmed_bytes += logger::trim_heap();
    }
    if (std::chrono::duration<double>(now - last_status).count() >= o.status_interval_s) {
      last_status = now;
      const auto m = logger::memory_use();
      spdlog::info(
          "{} samples, {:.1f} MB written, RSS {:.2f} MB (peak {:.2f}; anonymous {:.2f}, file-backed {:.2f}), heap in "
          "use {:.2f} MB, heap free {:.2f} MB, chunk index spilled {:.1f} kB, trimmed {:.2f} MB",
          recorder.total_samples(), static_cast<double>(recorder.writer().bytes_written()) / 1e6,
          static_cast<double>(m.rss_bytes) / 1e6, static_cast<double>(m.peak_rss_bytes) / 1e6,
          static_cast<double>(m.rss_anon_bytes) / 1e6, static_cast<double>(m.rss_file_bytes) / 1e6,
          static_cast<double>(m.heap_in_use_bytes) / 1e6, static_cast<double>(m.heap_free_bytes) / 1e6,
          static_cast<double>(recorder.writer().chunk_index_bytes()) / 1e3, static_cast<double>(trimmed_bytes) / 1e6);
      trimmed_bytes = 0;
      heartbeat.set_progress(recorder.total_samples(), 0.0);
    }
  }
  heartbeat.set_state(trustfly_SERVICE_STATE_STOPPING, stop_reason);
  recorder.finish();
  const double wall_s = std::chrono::duration<double>(Clock::now() - started).count();

  std::uint64_t gaps = 0, lost = 0;
  for (const auto& [spec, c] : recorder.counters()) {
    spdlog::info("  {:<46} {:>9} samples {:>11} bytes  gaps {} (missing {})  lost {}", spec->name, c.samples, c.bytes,
                 c.gaps, c.missing_steps, c.lost_by_dds);
    gaps += c.gaps;
    lost += c.lost_by_dds;
  }
  const auto memory = logger::memory_use();
  spdlog::info("stopped ({}): {} samples in {:.2f} s, {} bytes to {}, peak RSS {:.1f} MB, {} gap(s), {} lost",
               stop_reason, recorder.total_samples(), wall_s, recorder.writer().bytes_written(), o.out,
               static_cast<double>(memory.peak_rss_bytes) / 1e6, gaps, lost);
  if (!o.stats_path.empty()) {
    std::ofstream(o.stats_path) << stats_json(recorder, stop_reason, wall_s);
  }
  heartbeat.set_state(trustfly_SERVICE_STATE_FINISHED, stop_reason);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-logger: record trustfly topics as raw CDR into an indexed MCAP file", "trustfly-logger"};
  LoggerOptions o;
  app.add_option("--out", o.out,
                 "MCAP file to write (replaced if it exists); default under trustfly up: $TRUSTFLY_RUN_DIR/run.mcap");
  app.add_option("--domain", o.domain_id, "DDS domain id")->capture_default_str();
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
  app.add_option("--stop-on", o.stop_on, "stop when this service's heartbeat turns FINISHED (\"\": never)")
      ->capture_default_str();
  app.add_option("--stop-count", o.stop_count,
                 "a fleet: stop once the --stop-on service of this many vehicles has finished")
      ->check(CLI::Range(1u, 4096u))
      ->capture_default_str();
  app.add_option("--linger", o.linger_s, "after that, keep recording this long for the last samples, s")
      ->capture_default_str();
  app.add_option("--max-duration", o.max_duration_s, "stop after this many seconds (0: no limit)");
  app.add_option("--stats", o.stats_path, "write per-topic counts, gaps, losses and peak RSS as JSON to this file");
  app.add_option("--status-interval", o.status_interval_s, "log counts and memory (RSS, heap) this often, s")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--trim-interval", o.trim_interval_s, "return free heap pages to the system this often, s (0: never)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("--vehicle-id", o.vehicle_id, "vehicle id of the logger's own heartbeat")->capture_default_str();
  app.add_option("--scenario", o.scenario, "the run's scenario file: recorded as the metadata record trustfly_run");
  app.add_option("--mode", o.mode, "lockstep: also record the first steps of streams matched late")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--seed", o.seed, "the run's seed (metadata; default: the scenario's)");
  app.add_option("--duration", o.duration_s, "the run's duration override, s (metadata)");
  app.add_option("--peer-timeout", o.peer_timeout_s, "accepted from trustfly up; the logger waits for nobody");
  app.add_option("--controller", o.controller, "the controller flown, for the metadata (default: the scenario's)");
  CLI11_PARSE(app, argc, argv);
  tf::core::init_logging("logger", o.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("logger", [&] { return run(o); });
}
