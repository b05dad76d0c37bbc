#include "up_run.hpp"

#include <string.h>

#include <chrono>
#include <cstdio>
#include <deque>

#include <spdlog/spdlog.h>

#include "up_setup.hpp"

namespace tf::cli {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

double seconds_of(Clock::time_point t) { return std::chrono::duration<double>(t.time_since_epoch()).count(); }
double now_s() { return seconds_of(Clock::now()); }

class Driver {
 public:
  Driver(const deploy::Manifest& m, launch::Supervision& machine, launch::Processes& processes)
      : manifest_(m), machine_(machine), processes_(processes), records_(m.services.size()) {}

  void apply(launch::Actions actions) {
    std::deque<launch::Action> queue(actions.begin(), actions.end());
    while (!queue.empty()) {
      const launch::Action a = std::move(queue.front());
      queue.pop_front();
      launch::Actions more;
      switch (a.kind) {
        case launch::Action::Kind::kLog:
          if (a.level == launch::Action::Level::kInfo) spdlog::info("{}", a.text);
          if (a.level == launch::Action::Level::kWarn) spdlog::warn("{}", a.text);
          if (a.level == launch::Action::Level::kError) spdlog::error("{}", a.text);
          break;
        case launch::Action::Kind::kStart:
          if (!machine_.over()) more = start(a.service);  // not after a start in the same batch failed
          break;
        case launch::Action::Kind::kKill: processes_.kill(a.service); break;
        case launch::Action::Kind::kStopAll: break;  // supervise_run stops them once the machine is over
      }
      queue.insert(queue.end(), more.begin(), more.end());
    }
  }

  void ended(const std::vector<launch::Processes::Exit>& exits) {
    for (const auto& e : exits) {
      ServiceRecord& r = records_.at(e.id);
      r.last_exit = e.status;
      r.peak_rss_mb = std::max(r.peak_rss_mb, e.status.peak_rss_mb);
      r.rss = e.rss;
      apply(machine_.exited(e.id, {e.pid, e.status.success(), e.status.describe()}, now_s()));
    }
  }

  std::vector<ServiceRecord> records() && { return std::move(records_); }

 private:
  launch::Actions start(std::size_t i) {
    try {
      const pid_t pid = processes_.start(i);
      const auto& s = manifest_.services[i];
      const unsigned restarts = machine_.status(i).restarts;
      spdlog::info("started {} (pid {}, {}{}): {}", s.name, pid, placement(s),
                   restarts ? ", restart " + std::to_string(restarts) : "", command_line(processes_.spec(i)));
      return machine_.started(i, pid, now_s());
    } catch (const std::exception& ex) {
      return machine_.start_failed(i, ex.what());
    }
  }

  const deploy::Manifest& manifest_;
  launch::Supervision& machine_;
  launch::Processes& processes_;
  std::vector<ServiceRecord> records_;
};

}  // namespace

std::string ServiceRecord::memory_text() const {
  if (!last_exit) return {};
  char text[96];
  if (rss.sampled) {
    std::snprintf(text, sizeof text, ", peak RSS %.1f MB (%.1f MB after %lld s, %.1f MB at the end)", peak_rss_mb,
                  rss.settled_mb, static_cast<long long>(launch::Processes::kRssSettle.count()), rss.newest_mb);
  } else {
    std::snprintf(text, sizeof text, ", peak RSS %.1f MB", peak_rss_mb);
  }
  return text;
}

std::vector<ServiceRecord> supervise_run(const deploy::Manifest& manifest, launch::Supervision& machine,
                                         launch::Processes& processes, RunMonitor& monitor,
                                         ForeignWriterWatch& foreign) {
  Driver driver(manifest, machine, processes);
  driver.apply(machine.begin(now_s()));
  while (!machine.over()) {
    const bool waiting = machine.phase() == launch::Supervision::Phase::kForeignWait;
    const auto exits = processes.poll(milliseconds(waiting ? 50 : 10));
    monitor.poll();
    foreign.poll();
    if (const int signo = processes.stop_signal(); signo != 0) driver.apply(machine.stop_signal(signo, sigabbrev_np(signo)));
    driver.ended(exits);
    for (std::size_t i = 0; i < manifest.services.size(); ++i) {
      if (!processes.running(i)) continue;
      if (const HeartbeatSeen* hb = monitor.heartbeat(processes.pid(i)))
        machine.heartbeat(i, processes.pid(i), beat_state(hb->state), hb->detail, seconds_of(hb->received_at));
    }
    for (const auto& role : manifest.foreign_roles)
      if (foreign.discovered(role)) machine.foreign_writer_seen(role);
    driver.apply(machine.tick(now_s()));
  }
  const std::vector<std::size_t> order = machine.stop_order();
  for (const auto id : order)
    if (processes.running(id)) spdlog::info("stopping {} (pid {})", processes.spec(id).name, processes.pid(id));
  const auto grace = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(manifest.stop_timeout_s));
  driver.ended(processes.stop_all(order, grace));
  monitor.poll();
  std::string pids;
  for (pid_t p : processes.started_pids()) pids += (pids.empty() ? "" : " ") + std::to_string(p);
  spdlog::info("all services stopped (pids {})", pids);
  return std::move(driver).records();
}

}  // namespace tf::cli
