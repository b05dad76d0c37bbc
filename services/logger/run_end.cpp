#include "run_end.hpp"

#include <spdlog/spdlog.h>

#include "trustfly.h"

namespace tf::logger {

void add_run_end_options(CLI::App& app, RunEndRules& rules) {
  app.add_option("--stop-on", rules.stop_on, "stop when this service's heartbeat turns FINISHED (\"\": never)")
      ->capture_default_str();
  app.add_option("--stop-count", rules.stop_count,
                 "a fleet: stop once the --stop-on service of this many vehicles has finished")
      ->check(CLI::Range(1u, 4096u))
      ->capture_default_str();
  app.add_option("--linger", rules.linger_s, "after that, keep recording this long for the last samples, s")
      ->capture_default_str();
  app.add_option("--max-duration", rules.max_duration_s, "stop after this many seconds (0: no limit)");
}

RunEnd::RunEnd(RunEndRules rules, Clock::time_point started, std::int64_t started_wall_ns)
    : rules_(std::move(rules)), started_(started), started_wall_ns_(started_wall_ns) {}

bool RunEnd::on_heartbeat(const dds::HeartbeatPeek& beat, Clock::time_point now) {
  if (rules_.stop_on.empty() || beat.service_name != rules_.stop_on) return false;
  if (seen_working_.size() >= kMaxWatchedPids && !seen_working_.contains(beat.pid)) {
    if (refused_++ == 0)
      spdlog::warn("heartbeats of '{}' from more than {} pids: the others are ignored", rules_.stop_on,
                   kMaxWatchedPids);
    return false;
  }
  if (beat.state != trustfly_SERVICE_STATE_FINISHED) {
    seen_working_[beat.pid] = true;
    return false;
  }
  const bool fresh = seen_working_[beat.pid] || beat.source_wall_time_ns >= started_wall_ns_;
  if (!fresh || finished_at_ || !vehicles_finished_.insert(beat.vehicle_id).second ||
      vehicles_finished_.size() < rules_.stop_count)
    return false;
  finished_at_ = now;
  spdlog::info("{} (pid {}) finished; recording {} s more", beat.service_name, beat.pid, rules_.linger_s);
  return true;
}

std::string RunEnd::stop_reason(Clock::time_point now, std::size_t samples, bool signal) const {
  std::string reason;
  if (signal) reason = "signal";
  if (finished_at_) {
    const double since_s = std::chrono::duration<double>(now - *finished_at_).count();
    // Quiet (the poll brought nothing) after the linger, or a hard stop at 10x.
    if ((since_s >= rules_.linger_s && samples == 0) || since_s >= 10.0 * rules_.linger_s)
      reason = rules_.stop_on + " finished";
  }
  if (rules_.max_duration_s > 0 && std::chrono::duration<double>(now - started_).count() >= rules_.max_duration_s)
    reason = "max duration";
  return reason;
}

}  // namespace tf::logger
