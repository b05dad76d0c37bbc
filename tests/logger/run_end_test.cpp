// The logger's end-of-recording rules on hand-made heartbeats: a fresh FINISHED of the
// watched service ends the run after the linger, a stale one from an earlier run does
// not, a fleet waits for stop_count vehicles, and the pid map stays bounded.
#include <gtest/gtest.h>

#include "run_end.hpp"
#include "trustfly.h"

namespace {

using tf::dds::HeartbeatPeek;
using tf::logger::RunEnd;
using tf::logger::RunEndRules;
using namespace std::chrono_literals;

constexpr std::int64_t kStartWallNs = 1'000'000'000'000;
const RunEnd::Clock::time_point kT0{};

HeartbeatPeek beat(std::string name, std::int32_t pid, std::uint32_t state, std::int64_t sent_wall_ns,
                   std::uint32_t vehicle = 1) {
  HeartbeatPeek b;
  b.service_name = std::move(name);
  b.pid = pid;
  b.state = state;
  b.source_wall_time_ns = sent_wall_ns;
  b.vehicle_id = vehicle;
  return b;
}

RunEndRules rules(double linger_s = 0.5, std::uint32_t stop_count = 1) {
  RunEndRules r;
  r.linger_s = linger_s;
  r.stop_count = stop_count;
  return r;
}

TEST(LoggerRunEnd, FreshFinishedEndsAfterTheLingerOnceQuiet) {
  RunEnd end(rules(0.5), kT0, kStartWallNs);
  EXPECT_FALSE(end.on_heartbeat(beat("plant", 10, trustfly_SERVICE_STATE_RUNNING, kStartWallNs - 5), kT0));
  EXPECT_TRUE(end.on_heartbeat(beat("plant", 10, trustfly_SERVICE_STATE_FINISHED, kStartWallNs - 1), kT0 + 1s));
  EXPECT_TRUE(end.run_finished());
  EXPECT_EQ(end.stop_reason(kT0 + 1s + 400ms, 0, false), "");   // still lingering
  EXPECT_EQ(end.stop_reason(kT0 + 1s + 600ms, 3, false), "");   // samples still coming
  EXPECT_EQ(end.stop_reason(kT0 + 1s + 600ms, 0, false), "plant finished");
  EXPECT_EQ(end.stop_reason(kT0 + 1s + 5s, 7, false), "plant finished");  // 10x the linger: stop anyway
}

TEST(LoggerRunEnd, StaleFinishedFromAnEarlierRunIsIgnored) {
  RunEnd end(rules(), kT0, kStartWallNs);
  // Never seen working, sent before the logger started: the transient-local leftover.
  EXPECT_FALSE(end.on_heartbeat(beat("plant", 10, trustfly_SERVICE_STATE_FINISHED, kStartWallNs - 1), kT0));
  EXPECT_FALSE(end.run_finished());
  // A run so short that only its FINISHED was seen, sent after the start, counts.
  EXPECT_TRUE(end.on_heartbeat(beat("plant", 11, trustfly_SERVICE_STATE_FINISHED, kStartWallNs + 1), kT0));
}

TEST(LoggerRunEnd, OtherServicesAndAnEmptyStopOnNeverEndTheRun) {
  RunEnd end(rules(), kT0, kStartWallNs);
  EXPECT_FALSE(end.on_heartbeat(beat("controller", 3, trustfly_SERVICE_STATE_FINISHED, kStartWallNs + 1), kT0));
  RunEndRules never = rules();
  never.stop_on = "";
  RunEnd forever(never, kT0, kStartWallNs);
  EXPECT_FALSE(forever.on_heartbeat(beat("plant", 3, trustfly_SERVICE_STATE_FINISHED, kStartWallNs + 1), kT0));
  EXPECT_EQ(forever.stop_reason(kT0 + 1h, 0, false), "");
}

TEST(LoggerRunEnd, AFleetWaitsForStopCountDistinctVehicles) {
  RunEnd end(rules(0.5, 2), kT0, kStartWallNs);
  EXPECT_FALSE(end.on_heartbeat(beat("plant", 10, trustfly_SERVICE_STATE_FINISHED, kStartWallNs + 1, 1), kT0));
  // The same vehicle again (a restarted plant) is still one vehicle.
  EXPECT_FALSE(end.on_heartbeat(beat("plant", 12, trustfly_SERVICE_STATE_FINISHED, kStartWallNs + 2, 1), kT0));
  EXPECT_FALSE(end.run_finished());
  EXPECT_TRUE(end.on_heartbeat(beat("plant", 11, trustfly_SERVICE_STATE_FINISHED, kStartWallNs + 3, 2), kT0));
  // Only the first completion starts the linger.
  EXPECT_FALSE(end.on_heartbeat(beat("plant", 13, trustfly_SERVICE_STATE_FINISHED, kStartWallNs + 4, 3), kT0));
}

TEST(LoggerRunEnd, WatchedPidsAreBounded) {
  RunEnd end(rules(), kT0, kStartWallNs);
  for (std::int32_t pid = 1; pid <= static_cast<std::int32_t>(RunEnd::kMaxWatchedPids); ++pid)
    end.on_heartbeat(beat("plant", pid, trustfly_SERVICE_STATE_RUNNING, kStartWallNs), kT0);
  EXPECT_EQ(end.refused_beats(), 0u);
  EXPECT_FALSE(end.on_heartbeat(beat("plant", 100000, trustfly_SERVICE_STATE_FINISHED, kStartWallNs + 1), kT0));
  EXPECT_EQ(end.refused_beats(), 1u);
  EXPECT_FALSE(end.run_finished());
  // A pid already watched is still heard.
  EXPECT_TRUE(end.on_heartbeat(beat("plant", 7, trustfly_SERVICE_STATE_FINISHED, kStartWallNs - 1), kT0));
}

TEST(LoggerRunEnd, SignalAndMaxDuration) {
  RunEndRules r = rules();
  r.max_duration_s = 10.0;
  RunEnd end(r, kT0, kStartWallNs);
  EXPECT_EQ(end.stop_reason(kT0 + 1s, 0, false), "");
  EXPECT_EQ(end.stop_reason(kT0 + 1s, 0, true), "signal");
  EXPECT_EQ(end.stop_reason(kT0 + 10s, 0, true), "max duration");
}

}  // namespace
