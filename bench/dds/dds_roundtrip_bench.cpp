// Round-trip latency of our DDS layer against Cyclone's own ddsperf, in the same run.
//
//   bench_dds_roundtrip [--seconds S] [--ddsperf PATH]
//
// 1. ddsperf pong + ddsperf ping (waitset mode, 12-byte samples) for S seconds; ddsperf
//    reports half round trips, which we double.
// 2. This binary as pong (a child process) + this binary as ping, through tf::dds
//    Reader/Writer (loaned take, reliable keep-last 1), for S seconds,
//    with trustfly::GroundEffectSelection samples (36 bytes).
// Both triggering modes are measured like for like: listener (the callback answers on
// Cyclone's receive thread; ddsperf's default) and waitset (an application thread
// wakes per sample). Both use the built-in loopback configuration. Prints medians, p99
// and the ratios.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "tf/dds/endpoint.hpp"

extern char** environ;
using namespace std::chrono_literals;
namespace tfd = tf::dds;

namespace {

constexpr tfd::TopicSpec kPing{"bench_ping", "trustfly/bench/ping", "trustfly::GroundEffectSelection",
                               tfd::Reliability::kReliable, tfd::Durability::kVolatile, 1,
                               std::chrono::nanoseconds(0), std::chrono::nanoseconds(0), "bench", "", "",
                               tfd::DestinationOrder::kBySourceTimestamp};
constexpr tfd::TopicSpec kPong{"bench_pong", "trustfly/bench/pong", "trustfly::GroundEffectSelection",
                               tfd::Reliability::kReliable, tfd::Durability::kVolatile, 1,
                               std::chrono::nanoseconds(0), std::chrono::nanoseconds(0), "bench", "", "",
                               tfd::DestinationOrder::kBySourceTimestamp};

struct Stats {
  double median_us = 0, p99_us = 0, mean_us = 0;
  std::size_t count = 0;
};

Stats stats_of(std::vector<double> rtt_us) {
  Stats s;
  if (rtt_us.empty()) return s;
  std::sort(rtt_us.begin(), rtt_us.end());
  s.count = rtt_us.size();
  s.median_us = rtt_us[rtt_us.size() / 2];
  s.p99_us = rtt_us[std::min(rtt_us.size() - 1, rtt_us.size() * 99 / 100)];
  double sum = 0;
  for (double v : rtt_us) sum += v;
  s.mean_us = sum / static_cast<double>(rtt_us.size());
  return s;
}

pid_t spawn(const std::vector<std::string>& argv, const std::string& stdout_path = "") {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!stdout_path.empty())
    posix_spawn_file_actions_addopen(&actions, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  if (posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) {
    std::fprintf(stderr, "cannot start %s\n", args[0]);
    std::exit(2);
  }
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

enum class Mode { kWaitset, kListener };
const char* mode_name(Mode m) { return m == Mode::kWaitset ? "waitset" : "listener"; }

int run_pong(std::uint32_t domain, Mode mode) {
  tfd::Participant participant({domain, {}});
  tfd::Reader<trustfly_GroundEffectSelection> ping(participant, kPing);
  tfd::Writer<trustfly_GroundEffectSelection> pong(participant, kPong);
  auto answer = [&] {
    ping.take_each([&](const trustfly_GroundEffectSelection& s, const dds_sample_info_t&) { pong.write(s); });
  };
  if (mode == Mode::kListener) {
    ping.on_data_available(answer);
    pause();  // until SIGTERM
    return 0;
  }
  while (true) {
    if (!ping.wait(5s)) return 0;  // ping is gone
    answer();
  }
}

Stats run_ping(std::uint32_t domain, const std::string& self, double seconds, Mode mode) {
  const pid_t child = spawn({self, "--pong", std::to_string(domain), mode_name(mode)});
  tfd::Participant participant({domain, {}});
  tfd::Writer<trustfly_GroundEffectSelection> ping(participant, kPing);
  tfd::Reader<trustfly_GroundEffectSelection> pong(participant, kPong);
  if (!ping.wait_for_readers(1, 20s) || !pong.wait_for_writers(1, 20s)) {
    std::fprintf(stderr, "pong did not match\n");
    std::exit(2);
  }
  std::vector<double> rtt_us;
  rtt_us.reserve(1'000'000);
  trustfly_GroundEffectSelection sample{};
  auto sent_at = std::chrono::steady_clock::now();
  const auto end = sent_at + std::chrono::duration<double>(seconds);
  // Called with each pong: record its round trip (after 1000 warm-up ones), send the next.
  auto on_pong = [&](const trustfly_GroundEffectSelection& s, const dds_sample_info_t&) {
    if (s.step != sample.step) return;
    const auto now = std::chrono::steady_clock::now();
    if (sample.step >= 1000) rtt_us.push_back(std::chrono::duration<double, std::micro>(now - sent_at).count());
    if (now >= end) return;
    ++sample.step;
    sent_at = std::chrono::steady_clock::now();
    ping.write(sample);
  };
  if (mode == Mode::kListener) {
    pong.on_data_available([&] { pong.take_each(on_pong); });
    sent_at = std::chrono::steady_clock::now();
    ping.write(sample);
    std::this_thread::sleep_until(end + 100ms);
    pong.on_data_available({});
  } else {
    sent_at = std::chrono::steady_clock::now();
    ping.write(sample);
    while (std::chrono::steady_clock::now() < end) {
      if (pong.wait(1s)) pong.take_each(on_pong);
    }
  }
  kill(child, SIGTERM);
  waitpid(child, nullptr, 0);
  return stats_of(std::move(rtt_us));
}

// ddsperf prints lines like "... size 12 mean 14.6us min 8.3us 50% 14.3us 90% 14.6us
// 99% 23.8us max 949.5us cnt 33930" once a second; each counts that second's pongs.
Stats run_ddsperf(std::uint32_t domain, const std::string& ddsperf, double seconds, Mode mode) {
  const std::string out = "/tmp/trustfly-ddsperf-" + std::to_string(getpid()) + ".txt";
  const std::string duration = std::to_string(static_cast<int>(seconds) + 1);
  const std::string dom = std::to_string(domain);
  const pid_t pong = spawn({ddsperf, "-D", std::to_string(static_cast<int>(seconds) + 3), "-i", dom, "pong", mode_name(mode)}, "/dev/null");
  const pid_t ping = spawn({ddsperf, "-D", duration, "-i", dom, "ping", mode_name(mode)}, out);
  waitpid(ping, nullptr, 0);
  kill(pong, SIGTERM);
  waitpid(pong, nullptr, 0);
  std::ifstream in(out);
  const std::regex line(R"(mean ([0-9.]+)us min [0-9.]+us 50% ([0-9.]+)us 90% [0-9.]+us 99% ([0-9.]+)us .* cnt ([0-9]+))");
  std::string text;
  double weighted_median = 0, weighted_p99 = 0, weighted_mean = 0;
  std::size_t total = 0;
  bool first = true;
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (!std::regex_search(l, m, line)) continue;
    if (first) {  // the first second includes discovery and warm-up
      first = false;
      continue;
    }
    const auto n = std::stoul(m[4]);
    weighted_mean += std::stod(m[1]) * 2 * static_cast<double>(n);  // half RTT -> RTT
    weighted_median += std::stod(m[2]) * 2 * static_cast<double>(n);
    weighted_p99 += std::stod(m[3]) * 2 * static_cast<double>(n);
    total += n;
  }
  std::remove(out.c_str());
  Stats s;
  if (total == 0) {
    std::fprintf(stderr, "ddsperf produced no latency lines\n");
    std::exit(2);
  }
  s.count = total;
  s.mean_us = weighted_mean / static_cast<double>(total);
  s.median_us = weighted_median / static_cast<double>(total);
  s.p99_us = weighted_p99 / static_cast<double>(total);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 5.0;
  std::string ddsperf = "/usr/bin/ddsperf";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--pong" && i + 2 < argc) {
      const auto domain = static_cast<std::uint32_t>(std::stoul(argv[i + 1]));
      return run_pong(domain, std::string(argv[i + 2]) == "listener" ? Mode::kListener : Mode::kWaitset);
    }
    if (a == "--seconds" && i + 1 < argc) seconds = std::stod(argv[++i]);
    else if (a == "--ddsperf" && i + 1 < argc) ddsperf = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--seconds S] [--ddsperf PATH]\n", argv[0]);
      return 2;
    }
  }
  // ddsperf only knows CYCLONEDDS_URI; give it the same loopback config our layer uses.
  const std::string config = "/tmp/trustfly-bench-loopback-" + std::to_string(getpid()) + ".xml";
  {
    std::ofstream f(config);
    f << tfd::builtin_loopback_config();
  }
  setenv("CYCLONEDDS_URI", ("file://" + config).c_str(), 1);
  const std::uint32_t domain = 100 + static_cast<std::uint32_t>(getpid()) % 100;
  std::printf("DDS round trip over loopback, like for like per triggering mode\n");
  std::printf("(2 alternating rounds of %.1f s per implementation and mode; ddsperf's half round trips doubled)\n", seconds / 2);
  std::printf("%-10s %-28s %10s %10s %10s %12s\n", "mode", "implementation", "median_us", "p99_us", "mean_us", "round_trips");
  for (Mode mode : {Mode::kListener, Mode::kWaitset}) {
    // Alternate so that drift in machine load affects both alike.
    std::array<Stats, 2> raw{}, ours{};
    for (int round = 0; round < 2; ++round) {
      raw[round] = run_ddsperf(domain, ddsperf, seconds / 2, mode);
      ours[round] = run_ping(domain, argv[0], seconds / 2, mode);
    }
    auto merge = [](const std::array<Stats, 2>& r) {
      Stats m;
      m.count = r[0].count + r[1].count;
      m.median_us = (r[0].median_us + r[1].median_us) / 2;
      m.p99_us = (r[0].p99_us + r[1].p99_us) / 2;
      m.mean_us = (r[0].mean_us + r[1].mean_us) / 2;
      return m;
    };
    const Stats a = merge(raw), b = merge(ours);
    std::printf("%-10s %-28s %10.2f %10.2f %10.2f %12zu\n", mode_name(mode), "cyclone ddsperf", a.median_us, a.p99_us, a.mean_us, a.count);
    std::printf("%-10s %-28s %10.2f %10.2f %10.2f %12zu\n", mode_name(mode), "trustfly tf::dds", b.median_us, b.p99_us, b.mean_us, b.count);
    std::printf("%-10s ratio trustfly/ddsperf: median %.3f, p99 %.3f\n", mode_name(mode), b.median_us / a.median_us, b.p99_us / a.p99_us);
    std::fflush(stdout);
  }
  std::remove(config.c_str());
  return 0;
}
