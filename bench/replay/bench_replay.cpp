// bench_replay: how fast `trustfly replay --fast` republishes a recording with no loss,
// beside what raw DDS carries on this machine, measured in one command.
//   0. writes a recording: --steps lockstep steps of four topics (true and measured
//      state, command, controller status; real CDR from the codec), 500 Hz log times;
//   1. raw DDS: this process publishes the same CDR samples from memory with raw
//      writers (keep-all, reliable, as replay's) to a sink process (this binary, `sink`
//      mode) and waits for the acknowledgements: the ceiling;
//   2. `trustfly replay --fast` of the file to a fresh sink: the default (the writers'
//      flow control only) and with explicit acknowledgement waits every 4096 and 256
//      messages (--batch).
// Every phase runs --repeats times, interleaved; the sink's count must equal what was
// sent (else LOSS). Rates are messages (and CDR MB) over first write .. last ack.
// Usage: bench_replay [--steps N] [--repeats R] [--dir DIR]
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/qos_metadata.hpp"
#include "tf/dds/raw.hpp"
#include "tf/idl/idl_text.hpp"
#include "tf/mcap/writer.hpp"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;
namespace tfd = tf::dds;
std::atomic<bool> g_stop{false};
const char* kTopics[] = {"state_true", "state_measured", "actuator_command", "controller_status"};

tfd::QosOverrides replay_like_qos() {
  tfd::QosOverrides o;
  o.history_depth = 0;  // as trustfly replay: keep all, block while acknowledgements lag
  o.max_blocking = std::chrono::seconds(30);
  return o;
}

struct Sample {
  std::size_t topic;
  std::vector<std::byte> cdr;
  std::int64_t publish_ns;
};

std::vector<Sample> make_samples(std::uint64_t steps) {
  std::vector<Sample> out;
  trustfly_VehicleState s{};
  trustfly_ActuatorCommand c{};
  trustfly_ControllerStatus st{};
  std::snprintf(c.controller_id, sizeof c.controller_id, "bench");
  std::snprintf(st.controller_id, sizeof st.controller_id, "bench");
  const std::int64_t t0 = 1'700'000'000'000'000'000;
  for (std::uint64_t k = 0; k < steps; ++k) {
    const std::int64_t t = t0 + static_cast<std::int64_t>(k) * 2'000'000;  // 500 Hz
    s.vehicle_id = c.vehicle_id = st.vehicle_id = 1;
    s.step = c.step = st.step = k;
    s.sim_time_s = c.sim_time_s = st.sim_time_s = 0.002 * static_cast<double>(k);
    s.position_ned_m[0] = static_cast<double>(k);
    out.push_back({0, tfd::encode(s), t});
    out.push_back({1, tfd::encode(s), t + 1000});
    c.thrust_N = 0.5 * static_cast<double>(k);
    out.push_back({2, tfd::encode(c), t + 50'000});
    out.push_back({3, tfd::encode(st), t + 60'000});
  }
  return out;
}

void write_recording(const std::filesystem::path& path, const std::vector<Sample>& samples) {
  tf::mcap::Writer w(path);
  const auto idl = tf::idl::trustfly_idl_text();
  const std::span<const std::byte> idl_bytes(reinterpret_cast<const std::byte*>(idl.data()), idl.size());
  std::uint16_t channel[4];
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& spec = tfd::topic_spec(kTopics[i]);
    const auto schema = w.add_schema(std::string(spec.type_name), "omgidl", idl_bytes);
    channel[i] = w.add_channel(schema, std::string(spec.name), "cdr", tfd::qos_metadata(spec));
  }
  for (const auto& s : samples)
    w.write_message(channel[s.topic], static_cast<std::uint64_t>(s.publish_ns + 100'000),
                    static_cast<std::uint64_t>(s.publish_ns), s.cdr);
  w.close();
}

pid_t spawn(std::vector<std::string> argv, const std::string& stdout_path = "") {
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!stdout_path.empty())
    posix_spawn_file_actions_addopen(&actions, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    std::fprintf(stderr, "cannot start %s\n", args[0]);
    std::exit(1);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  return at == std::string::npos ? -1.0 : std::stod(json.substr(at + key.size() + 4));
}

int run_sink(std::uint32_t domain, const std::string& count_file) {
  struct sigaction action {};
  action.sa_handler = [](int) { g_stop.store(true); };
  sigaction(SIGTERM, &action, nullptr);
  tfd::Participant participant({domain, {}});
  tfd::QosOverrides keep_all;
  keep_all.history_depth = 0;
  keep_all.deadline = std::chrono::nanoseconds(0);
  std::vector<std::unique_ptr<tfd::RawReader>> readers;
  for (const char* id : kTopics) readers.push_back(std::make_unique<tfd::RawReader>(participant, tfd::topic_spec(id), keep_all));
  std::uint64_t count = 0, bytes = 0;
  auto drain = [&] {
    bool any = false;
    for (auto& r : readers) {
      const auto n = r->take_each([&](const tfd::RawSample& s) { bytes += s.cdr.size(); }, 1u << 16);
      count += n;
      any = any || n > 0;
    }
    return any;
  };
  while (!g_stop.load()) {
    if (!drain()) readers.front()->wait(std::chrono::milliseconds(1));
  }
  while (drain()) {
  }
  std::ofstream(count_file) << count << " " << bytes << "\n";
  return 0;
}

struct Phase {
  std::string name;
  std::vector<double> messages_per_s;
  std::vector<double> mb_per_s;
  std::uint64_t losses = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 4 && std::string(argv[1]) == "sink") return run_sink(static_cast<std::uint32_t>(std::stoul(argv[2])), argv[3]);
  std::uint64_t steps = 20000;
  int repeats = 3;
  std::filesystem::path dir = std::filesystem::temp_directory_path();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--steps") steps = std::stoull(argv[i + 1]);
    else if (a == "--repeats") repeats = std::stoi(argv[i + 1]);
    else if (a == "--dir") dir = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: bench_replay [--steps N] [--repeats R] [--dir DIR]\n");
      return 2;
    }
  }
  if (steps == 0 || repeats < 1) {
    std::fprintf(stderr, "bench_replay: --steps and --repeats must be at least 1\n");
    return 2;
  }
  const std::uint32_t domain = 100 + static_cast<std::uint32_t>(::getpid() % 50);
  const std::string self = std::filesystem::canonical("/proc/self/exe").string();
  const std::string tag = std::to_string(::getpid());
  const auto recording = dir / ("bench-replay-" + tag + ".mcap");
  const auto counts = dir / ("bench-replay-sink-" + tag);
  const auto summary = dir / ("bench-replay-" + tag + ".json");
  const std::vector<Sample> samples = make_samples(steps);
  write_recording(recording, samples);
  std::uint64_t total_bytes = 0;
  for (const auto& s : samples) total_bytes += s.cdr.size();
  std::printf("recording: %zu messages, %.2f MB of CDR, %.1f s of log time at 500 Hz (%s)\n", samples.size(),
              static_cast<double>(total_bytes) / 1e6, static_cast<double>(steps) * 0.002, recording.c_str());

  auto received = [&](pid_t sink) {
    ::kill(sink, SIGTERM);
    wait_exit(sink);
    std::uint64_t n = 0, b = 0;
    std::istringstream(read_text(counts)) >> n >> b;
    std::filesystem::remove(counts);
    return n;
  };
  Phase raw{"raw DDS (raw writers from memory)", {}, {}, 0};
  Phase replay0{"trustfly replay --fast", {}, {}, 0};
  Phase replay4096{"trustfly replay --fast --batch 4096", {}, {}, 0};
  Phase replay256{"trustfly replay --fast --batch 256", {}, {}, 0};

  for (int rep = 0; rep < repeats; ++rep) {
    {  // 1. raw DDS
      tfd::Participant participant({domain, {}});
      std::vector<std::unique_ptr<tfd::RawWriter>> writers;
      for (const char* id : kTopics)
        writers.push_back(std::make_unique<tfd::RawWriter>(participant, tfd::topic_spec(id), replay_like_qos()));
      const pid_t sink = spawn({self, "sink", std::to_string(domain), counts.string()});
      for (auto& w : writers)
        if (!w->wait_for_readers(1, std::chrono::seconds(30))) return 1;
      const auto start = Clock::now();
      for (const auto& s : samples) writers[s.topic]->write(s.cdr, s.publish_ns);
      for (auto& w : writers) dds_wait_for_acks(w->handle(), DDS_SECS(60));
      const double secs = std::chrono::duration<double>(Clock::now() - start).count();
      const std::uint64_t got = received(sink);
      raw.messages_per_s.push_back(static_cast<double>(samples.size()) / secs);
      raw.mb_per_s.push_back(static_cast<double>(total_bytes) / secs / 1e6);
      if (got != samples.size()) ++raw.losses;
    }
    for (Phase* phase : {&replay0, &replay4096, &replay256}) {  // 2. trustfly replay
      const pid_t sink = spawn({self, "sink", std::to_string(domain), counts.string()});
      const std::string batch = phase == &replay0 ? "0" : phase == &replay4096 ? "4096" : "256";
      const pid_t player = spawn({TRUSTFLY_EXE, "--log-level", "warn", "replay", recording.string(), "--fast", "--batch",
                                  batch, "--domain", std::to_string(domain), "--wait-for-readers", "1", "--wait-timeout",
                                  "30", "--json"},
                                 summary.string());
      const int rc = wait_exit(player);
      const std::string json = read_text(summary);
      const std::uint64_t got = received(sink);
      const double wall_s = json_number(json, "wall_s");
      if (rc != 0 || wall_s <= 0) {
        std::fprintf(stderr, "trustfly replay failed (exit %d): %s\n", rc, json.c_str());
        return 1;
      }
      phase->messages_per_s.push_back(static_cast<double>(samples.size()) / wall_s);
      phase->mb_per_s.push_back(static_cast<double>(total_bytes) / wall_s / 1e6);
      if (got != samples.size() || json_number(json, "messages") != static_cast<double>(samples.size())) ++phase->losses;
    }
  }
  std::filesystem::remove(recording);
  std::filesystem::remove(summary);

  std::printf("%-38s %14s %14s %14s %10s %8s\n", "phase", "median msg/s", "min msg/s", "median MB/s", "vs raw", "loss");
  const double raw_median = median(raw.messages_per_s);
  for (const Phase* p : {&raw, &replay0, &replay4096, &replay256}) {
    std::printf("%-38s %14.0f %14.0f %14.2f %10.3f %8s\n", p->name.c_str(), median(p->messages_per_s),
                *std::min_element(p->messages_per_s.begin(), p->messages_per_s.end()), median(p->mb_per_s),
                raw_median > 0 ? median(p->messages_per_s) / raw_median : 0.0,
                p->losses == 0 ? "none" : (std::to_string(p->losses) + " run(s)").c_str());
  }
  std::printf("(%d repeats each, interleaved; rates over first write .. last acknowledgement; loss = the sink's count "
              "differs from what was sent)\n",
              repeats);
  return 0;
}
