#pragma once
// When a recording ends: a signal, --max-duration, or the end of the run, which is the
// --stop-on service's heartbeat turning FINISHED on --stop-count vehicles, followed by
// --linger seconds for the last samples. Plain logic on the heartbeats the recorder
// peeks at, so it is tested without DDS (tests/logger/run_end_test.cpp).
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>

#include <CLI/CLI.hpp>

#include "tf/dds/cdr_peek.hpp"

namespace tf::logger {

struct RunEndRules {
  std::string stop_on = "plant";  ///< the service whose FINISHED ends the run ("": never)
  std::uint32_t stop_count = 1;   ///< a fleet: that many vehicles' stop_on services must finish
  double linger_s = 0.5;          ///< recording after that, for the last samples
  double max_duration_s = 0.0;    ///< 0: no limit
};

/// --stop-on, --stop-count, --linger and --max-duration.
void add_run_end_options(CLI::App& app, RunEndRules& rules);

class RunEnd {
 public:
  using Clock = std::chrono::steady_clock;
  /// Heartbeats under the watched name from more pids than this are ignored, so ever new
  /// pids cannot grow the logger.
  static constexpr std::size_t kMaxWatchedPids = 256;

  /// `started_wall_ns`: the logger's start on the wall clock, against which a beat's
  /// source time tells a fresh FINISHED from one left over by an earlier run.
  RunEnd(RunEndRules rules, Clock::time_point started, std::int64_t started_wall_ns);

  /// A recorded heartbeat. A FINISHED counts when its pid was seen in another state, or
  /// when it was sent after the logger started (a FINISHED from an earlier run, served by
  /// the transient-local history, does not; a run so short that it finished before the
  /// logger discovered it still does). True when this beat completes the stop count.
  bool on_heartbeat(const dds::HeartbeatPeek& beat, Clock::time_point now);

  /// After a poll that recorded `samples`: why the recording stops now ("signal",
  /// "<stop_on> finished", "max duration"; the later one wins), or "" to go on.
  std::string stop_reason(Clock::time_point now, std::size_t samples, bool signal) const;

  bool run_finished() const { return finished_at_.has_value(); }
  std::uint64_t refused_beats() const { return refused_; }
  const RunEndRules& rules() const { return rules_; }

 private:
  RunEndRules rules_;
  Clock::time_point started_;
  std::int64_t started_wall_ns_;
  std::map<std::int32_t, bool> seen_working_;  // pid -> seen in a state other than FINISHED
  std::set<std::uint32_t> vehicles_finished_;
  std::uint64_t refused_ = 0;
  std::optional<Clock::time_point> finished_at_;
};

}  // namespace tf::logger
