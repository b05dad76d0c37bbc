#pragma once
// The plant in real time: it advances on the wall clock at the control rate, holding the
// newest command and disturbance, and counts late commands, loop latency and wake-up
// jitter (constant memory whatever the run's length: counters and fixed histograms).
#include <chrono>
#include <string>

#include "endpoints.hpp"
#include "input_watch.hpp"
#include "trace_stream.hpp"
#include "tf/sim/latency_histogram.hpp"

namespace tf::plant {

struct RealtimeReport {
  std::uint64_t late_commands = 0;      // no command of step k by the tick of step k+1
  std::uint64_t missing_wrench = 0;     // same for the disturbance
  sim::LatencyHistogram loop_latency;   // state k published -> command k received
  sim::LatencyHistogram publish_time;   // writing the two states (where a stall would show)
};

/// Runs the scenario's steps on the clock; the figures go into `report` and the node's
/// tick statistics.
void run_realtime(service::Node& node, sim::PlantRole& plant, PlantEndpoints& io, InputWatch& watch,
                  TraceStream& trace, std::chrono::nanoseconds busy_wait, RealtimeReport& report);

/// The figures in 127 characters, for the heartbeat's detail (`trustfly status`, and
/// `trustfly up`'s summary from the FINISHED heartbeat).
std::string realtime_detail(const RealtimeReport& r, const service::Node::TickStats& ticks);

/// The run's figures in the log.
void log_realtime(const service::Node& node, const RealtimeReport& r, std::chrono::nanoseconds busy_wait);

}  // namespace tf::plant
