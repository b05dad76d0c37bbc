// bench_logger: how fast trustfly-logger records without loss, beside what DDS itself
// carries on this machine, measured in one command.
//   1. raw DDS: this process publishes as fast as reliable keep-all allows to a sink
//      process (this binary, `sink` mode) that takes the samples as raw CDR and drops them;
//   2. logger, flat out: the same publisher, trustfly-logger recording to a file;
//   3. logger, paced: the target rate (default 10,000 samples/s over four topics) for a
//      while, then the file is read back: recorded == published means no loss, and the
//      logger's peak RSS is reported, with its RSS every --rss-interval seconds (read
//      from /proc/<pid>/status by this process) and the growth rate from the first
//      sample after the warm-up to the last, in MB per hour.
// Usage: bench_logger [--seconds S] [--rate N] [--paced-seconds S] [--dir DIR]
//                     [--rss-interval S] [--logger EXE] [--logger-log FILE] [--domain N]
// The default domain is 201..230 (by pid), away from the tests' and other benchmarks';
// all three processes also carry a discovery tag of their own (isolated_config).
// --logger-log keeps the logger's own output (its memory lines: heap in use / free,
// chunk index spill) in FILE instead of dropping its info lines.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tf/dds/endpoint.hpp"
#include "tf/dds/raw.hpp"
#include "tf/mcap/reader.hpp"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;
namespace tfd = tf::dds;
std::atomic<bool> g_stop{false};

tfd::QosOverrides keep_all() {
  tfd::QosOverrides o;
  o.history_depth = 0;
  o.deadline = std::chrono::nanoseconds(0);
  o.max_blocking = std::chrono::seconds(30);
  return o;
}

const char* kTopics[] = {"state_true", "state_measured", "actuator_command", "controller_status"};

pid_t spawn(std::vector<std::string> argv, const std::string& output_file = "") {
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!output_file.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, output_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    std::fprintf(stderr, "posix_spawn %s: %s\n", args[0], std::strerror(rc));
    std::exit(1);
  }
  return pid;
}

/// Resident memory of another process, in bytes (0 if it is gone): all of it, the
/// anonymous part (heap, stacks: what the process allocated) and the file-backed part
/// (pages of its executable and shared libraries, mapped in as code paths first run).
struct Rss {
  std::uint64_t total = 0, anon = 0, file = 0;
};
Rss rss_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  Rss r;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) r.total = std::stoull(line.substr(6)) * 1024;
    if (line.rfind("RssAnon:", 0) == 0) r.anon = std::stoull(line.substr(8)) * 1024;
    if (line.rfind("RssFile:", 0) == 0) r.file = std::stoull(line.substr(8)) * 1024;
  }
  return r;
}

/// Prints a process's RSS every `interval_s` until stopped; keeps (elapsed s, RSS) pairs.
class RssSampler {
 public:
  RssSampler(pid_t pid, double interval_s) : pid_(pid), interval_s_(interval_s) {
    if (interval_s_ > 0) thread_ = std::thread([this] { run(); });
  }
  ~RssSampler() { stop(); }
  void stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  const std::vector<std::pair<double, double>>& samples() const { return samples_; }

 private:
  void run() {
    const auto start = Clock::now();
    auto next = start;
    while (!stop_.load()) {
      next += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(interval_s_));
      while (!stop_.load() && Clock::now() < next) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (stop_.load()) break;
      const double t = std::chrono::duration<double>(Clock::now() - start).count();
      const Rss rss = rss_of(pid_);
      const double mb = static_cast<double>(rss.total) / 1e6;
      samples_.emplace_back(t, mb);
      std::printf("  logger RSS at %7.0f s: %7.2f MB (anonymous %.2f, file-backed %.2f)\n", t, mb,
                  static_cast<double>(rss.anon) / 1e6, static_cast<double>(rss.file) / 1e6);
      std::fflush(stdout);
    }
  }
  pid_t pid_;
  double interval_s_;
  std::atomic<bool> stop_{false};
  std::vector<std::pair<double, double>> samples_;
  std::thread thread_;
};

int stop_and_wait(pid_t pid) {
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// The built-in loopback configuration with a discovery tag of its own: participants
/// with another tag (or none) never discover these, whatever domain they use, so no
/// test or other benchmark running meanwhile is recorded into the measurement.
std::string isolated_config(const std::string& tag) {
  std::string xml = tfd::builtin_loopback_config();
  const std::string discovery = "<Discovery>";
  const auto at = xml.find(discovery);
  if (at == std::string::npos) {
    std::fprintf(stderr, "bench_logger: the built-in Cyclone configuration has no <Discovery> element\n");
    std::exit(1);
  }
  xml.insert(at + discovery.size(), "<Tag>" + tag + "</Tag>");
  return xml;
}

int run_sink(std::uint32_t domain, const std::string& config, const std::string& count_file) {
  struct sigaction action {};
  action.sa_handler = [](int) { g_stop.store(true); };
  sigaction(SIGTERM, &action, nullptr);
  tfd::Participant participant({domain, config});
  std::vector<std::unique_ptr<tfd::RawReader>> readers;
  for (const char* id : kTopics) readers.push_back(std::make_unique<tfd::RawReader>(participant, tfd::topic_spec(id), keep_all()));
  std::uint64_t count = 0, bytes = 0;
  while (!g_stop.load()) {
    bool any = false;
    for (auto& r : readers) {
      const auto n = r->take_each([&](const tfd::RawSample& s) { bytes += s.cdr.size(); }, 1u << 16);
      count += n;
      any = any || n > 0;
    }
    if (!any) readers.front()->wait(std::chrono::milliseconds(1));
  }
  for (auto& r : readers) count += r->take_each([&](const tfd::RawSample& s) { bytes += s.cdr.size(); }, 1u << 30);
  std::ofstream(count_file) << count << " " << bytes << "\n";
  return 0;
}

struct Publisher {
  explicit Publisher(const tfd::Participant& p)
      : truth(p, tfd::topic_spec("state_true"), keep_all()),
        measured(p, tfd::topic_spec("state_measured"), keep_all()),
        command(p, tfd::topic_spec("actuator_command"), keep_all()),
        status(p, tfd::topic_spec("controller_status"), keep_all()) {}

  bool wait_for_reader() {
    using namespace std::chrono_literals;
    return truth.wait_for_readers(1, 30s) && measured.wait_for_readers(1, 30s) && command.wait_for_readers(1, 30s) &&
           status.wait_for_readers(1, 30s);
  }

  /// Publishes for `seconds` (at `rate` samples/s, or as fast as possible if 0); returns
  /// samples and bytes published and the seconds until every one was acknowledged.
  struct Result {
    std::uint64_t samples = 0;
    double seconds = 0;
  };
  Result publish(double seconds, double rate) {
    trustfly_VehicleState s{};
    trustfly_ActuatorCommand c{};
    trustfly_ControllerStatus st{};
    std::snprintf(c.controller_id, sizeof c.controller_id, "bench");
    std::snprintf(st.controller_id, sizeof st.controller_id, "bench");
    const auto start = Clock::now();
    const auto end = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    Result r;
    while (true) {
      const auto now = Clock::now();
      if (now >= end) break;
      if (rate > 0) {
        const double due = std::chrono::duration<double>(now - start).count() * rate;
        if (static_cast<double>(r.samples) >= due) {
          std::this_thread::sleep_for(std::chrono::microseconds(200));
          continue;
        }
      }
      // One "step": four samples, as a control loop writes them.
      s.step = c.step = st.step = step++;
      s.position_ned_m[0] = static_cast<double>(step);
      truth.write(s);
      measured.write(s);
      command.write(c);
      status.write(st);
      r.samples += 4;
    }
    for (auto h : {truth.handle(), measured.handle(), command.handle(), status.handle()})
      dds_wait_for_acks(h, DDS_SECS(60));
    r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return r;
  }

  tfd::Writer<trustfly_VehicleState> truth, measured;
  tfd::Writer<trustfly_ActuatorCommand> command;
  tfd::Writer<trustfly_ControllerStatus> status;
  std::uint64_t step = 0;
};

// Mean CDR bytes per sample (encapsulation header included), measured by the sink.
double g_bytes_per_sample = 0.0;

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint64_t json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  return at == std::string::npos ? 0 : std::stoull(json.substr(at + key.size() + 4));
}

/// Sum of every `"key": N` in the stats (per-topic fields).
std::uint64_t json_sum(const std::string& json, const std::string& key) {
  std::uint64_t sum = 0;
  const std::string needle = "\"" + key + "\": ";
  for (auto at = json.find(needle); at != std::string::npos; at = json.find(needle, at + 1))
    sum += std::stoull(json.substr(at + needle.size()));
  return sum;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 5 && std::string(argv[1]) == "sink")
    return run_sink(static_cast<std::uint32_t>(std::stoul(argv[2])), argv[3], argv[4]);
  double seconds = 3.0, rate = 10000.0, paced_seconds = 10.0, rss_interval_s = 0.0;
  std::uint32_t domain = 0;
  std::string logger_exe = TRUSTFLY_LOGGER_EXE, logger_log;
  std::filesystem::path dir = std::filesystem::temp_directory_path();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seconds") seconds = std::stod(argv[i + 1]);
    else if (a == "--rate") rate = std::stod(argv[i + 1]);
    else if (a == "--paced-seconds") paced_seconds = std::stod(argv[i + 1]);
    else if (a == "--dir") dir = argv[i + 1];
    else if (a == "--rss-interval") rss_interval_s = std::stod(argv[i + 1]);
    else if (a == "--domain") domain = static_cast<std::uint32_t>(std::stoul(argv[i + 1]));
    else if (a == "--logger") logger_exe = argv[i + 1];
    else if (a == "--logger-log") logger_log = argv[i + 1];
    else {
      std::fprintf(stderr,
                   "usage: bench_logger [--seconds S] [--rate N] [--paced-seconds S] [--dir DIR] [--rss-interval S] "
                   "[--logger EXE] [--logger-log FILE] [--domain N]\n");
      return 2;
    }
  }
  // Above the ids the tests (tests/support: 1..200) and the other benchmarks (100..199)
  // pick from: a test that happens to share the domain would be recorded too (its
  // samples counted, its participants in the logger's memory).
  if (domain == 0) domain = 201 + static_cast<std::uint32_t>(::getpid() % 30);
  const std::string self = std::filesystem::canonical("/proc/self/exe").string();
  const std::string config = isolated_config("bench-logger-" + std::to_string(::getpid()));
  tfd::Participant participant({domain, config});
  Publisher pub(participant);
  std::printf("%-34s %12s %10s %10s %10s %12s\n", "phase", "samples/s", "MB/s", "published", "recorded", "peak RSS MB");

  {  // 1. raw DDS
    const auto counts = dir / ("bench-logger-sink-" + std::to_string(::getpid()));
    const pid_t sink = spawn({self, "sink", std::to_string(domain), config, counts.string()});
    if (!pub.wait_for_reader()) return 1;
    const auto r = pub.publish(seconds, 0);
    stop_and_wait(sink);
    std::uint64_t received = 0, bytes = 0;
    std::istringstream(read_text(counts)) >> received >> bytes;
    g_bytes_per_sample = received > 0 ? static_cast<double>(bytes) / static_cast<double>(received) : 0.0;
    std::filesystem::remove(counts);
    const double sps = static_cast<double>(r.samples) / r.seconds;
    std::printf("%-34s %12.0f %10.1f %10llu %10llu %12s\n", "raw DDS (raw-CDR sink process)", sps,
                sps * g_bytes_per_sample / 1e6, static_cast<unsigned long long>(r.samples),
                static_cast<unsigned long long>(received), "-");
  }
  auto logger_phase = [&](const char* name, double secs, double target_rate, bool sample_rss) {
    const auto file = dir / ("bench-logger-" + std::to_string(::getpid()) + ".mcap");
    const auto stats = dir / ("bench-logger-" + std::to_string(::getpid()) + ".json");
    const bool keep_log = sample_rss && !logger_log.empty();
    const std::string status_every = std::to_string(rss_interval_s > 0 ? rss_interval_s : 60.0);
    const pid_t logger = spawn({logger_exe, "--out", file.string(), "--domain", std::to_string(domain), "--dds-config",
                                config, "--stop-on", "",
                                "--log-level", keep_log ? "info" : "warn", "--status-interval", status_every,
                                "--stats", stats.string()},
                               keep_log ? logger_log : "");
    if (!pub.wait_for_reader()) std::exit(1);
    RssSampler sampler(logger, sample_rss ? rss_interval_s : 0.0);
    const auto r = pub.publish(secs, target_rate);
    sampler.stop();
    stop_and_wait(logger);
    const std::string json = read_text(stats);
    tf::mcap::Reader reader(file);
    // Heartbeats are recorded too: count only the four benchmark topics.
    std::uint64_t bench_recorded = 0;
    for (const auto& [id, channel] : reader.summary().channels) {
      for (const char* t : kTopics)
        if (channel.topic == tfd::topic_spec(t).name) {
          const auto& counts = reader.summary().statistics->channel_message_counts;
          if (const auto it = counts.find(id); it != counts.end()) bench_recorded += it->second;
        }
    }
    const double sps = static_cast<double>(r.samples) / r.seconds;
    std::printf("%-34s %12.0f %10.1f %10llu %10llu %12.1f%s\n", name, sps, sps * g_bytes_per_sample / 1e6,
                static_cast<unsigned long long>(r.samples), static_cast<unsigned long long>(bench_recorded),
                static_cast<double>(json_number(json, "peak_rss_bytes")) / 1e6,
                bench_recorded == r.samples ? "" : "  LOSS");
    // One writer per benchmark topic (the per-step topics are the ones whose writers the
    // logger counts), else someone else's samples were recorded too.
    const std::uint64_t writers = json_sum(json, "writers");
    if (writers > std::size(kTopics))
      std::printf("  FOREIGN WRITERS: the logger heard %llu writers, expected %zu: the counts are not this run's\n",
                  static_cast<unsigned long long>(writers), std::size(kTopics));
    std::printf("  logger: gaps %llu, lost by DDS %llu, RSS at stop %.2f MB, heap in use %.2f MB, heap free %.2f MB, "
                "chunk index spilled %.1f kB, file %.1f MB\n",
                static_cast<unsigned long long>(json_sum(json, "gaps")),
                static_cast<unsigned long long>(json_sum(json, "lost_by_dds")),
                static_cast<double>(json_number(json, "rss_bytes")) / 1e6,
                static_cast<double>(json_number(json, "heap_in_use_bytes")) / 1e6,
                static_cast<double>(json_number(json, "heap_free_bytes")) / 1e6,
                static_cast<double>(json_number(json, "chunk_index_spill_bytes")) / 1e3,
                static_cast<double>(json_number(json, "file_bytes")) / 1e6);
    const auto& rss = sampler.samples();
    if (rss.size() >= 3) {
      // Growth from the second sample (past the warm-up) to the last, per hour.
      const auto& [t0, m0] = rss[1];
      const auto& [t1, m1] = rss.back();
      double low = m0, high = m0;
      for (std::size_t i = 1; i < rss.size(); ++i) {
        low = std::min(low, rss[i].second);
        high = std::max(high, rss[i].second);
      }
      std::printf("  logger RSS trend: %.2f MB at %.0f s -> %.2f MB at %.0f s (%+.2f MB/h; range %.2f-%.2f MB)\n", m0,
                  t0, m1, t1, (m1 - m0) / (t1 - t0) * 3600.0, low, high);
    }
    std::fflush(stdout);
    std::filesystem::remove(file);
    std::filesystem::remove(stats);
  };
  logger_phase("logger, flat out", seconds, 0, false);
  char label[64];
  std::snprintf(label, sizeof label, "logger, paced %.0f/s for %.0f s", rate, paced_seconds);
  logger_phase(label, paced_seconds, rate, true);
  return 0;
}
