#include "realtime.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

namespace tf::plant {
namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
std::string us(double s) { return fmt::format("{:.1f}", s * 1e6); }
}  // namespace

void run_realtime(service::Node& node, sim::PlantRole& plant, PlantEndpoints& io, InputWatch& watch,
                  TraceStream& trace, std::chrono::nanoseconds busy_wait, RealtimeReport& report) {
  const sim::ScenarioSpec& spec = node.spec();
  const std::uint64_t steps = spec.step_count();
  const auto status_every_steps = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(1.0 / spec.control_period_s));
  bridge::ActuatorCommand held_command;
  held_command.rotor_speed_cmd_radps = plant.plant().rotor_speed_radps();  // until the first command
  dynamics::DisturbanceInput held_wrench;
  node.wake_on(io.command);
  node.wake_on(io.wrench);
  node.run_ticks(busy_wait, [&](Clock::time_point next_tick) {
    const std::uint64_t k = plant.step();
    const auto published_at = Clock::now();
    io.publish(plant, node);
    report.publish_time.add(seconds_since(published_at));
    node.progress(k, plant.time_s());
    sim::StepRecord row = record_of(plant);
    if (k == steps) {
      trace.write(row);
      return false;
    }
    // Collect what arrives until the next tick; the newest command wins.
    bool command_on_time = false, wrench_on_time = false;
    while (true) {
      io.command.take_each([&](const trustfly_ActuatorCommand& m, const dds_sample_info_t&) {
        if (!watch.accept(m)) return;  // lost: the last valid command stays held
        held_command = bridge::actuator_command(m);
        if (m.step == k && !command_on_time) {
          command_on_time = true;
          report.loop_latency.add(seconds_since(published_at));
        }
      });
      io.wrench.take_each([&](const trustfly_DisturbanceWrench& m, const dds_sample_info_t&) {
        if (!watch.accept(m)) return;
        held_wrench = bridge::disturbance_total(m);
        wrench_on_time = wrench_on_time || m.step == k;
      });
      if (Clock::now() >= next_tick || (command_on_time && wrench_on_time)) break;
      node.wait_for_input(next_tick);
    }
    if (!command_on_time) ++report.late_commands;
    if (!wrench_on_time) ++report.missing_wrench;
    row.command = held_command;
    row.disturbance = held_wrench;
    plant.advance(held_command.rotor_speed_cmd_radps, held_wrench);
    watch.after_step(plant);
    trace.write(row);
    // Once a second, the figures so far in the heartbeat's detail.
    if ((k + 1) % status_every_steps == 0) node.running(realtime_detail(report, node.tick_stats()) + watch.refusals());
    return true;
  });
}

std::string realtime_detail(const RealtimeReport& r, const service::Node::TickStats& ticks) {
  const auto jitter = ticks.wakeup_jitter.summary();
  const auto latency = r.loop_latency.summary();  // "latency": state -> command
  return fmt::format("realtime: {} late, {} overruns; jitter p50/p99/max {}/{}/{} us; latency p50/p99/max {}/{}/{} us",
                     r.late_commands, ticks.overruns, us(jitter.p50_s), us(jitter.p99_s), us(jitter.max_s),
                     us(latency.p50_s), us(latency.p99_s), us(latency.max_s));
}

void log_realtime(const service::Node& node, const RealtimeReport& r, std::chrono::nanoseconds busy_wait) {
  const auto& ticks = node.tick_stats();
  const auto latency = r.loop_latency.summary();
  const auto jitter = ticks.wakeup_jitter.summary();
  const auto publish = r.publish_time.summary();
  spdlog::info("real time at {:.0f} Hz: {} late commands, {} missing disturbances, {} overruns of {} steps",
               1.0 / node.spec().control_period_s, r.late_commands, r.missing_wrench, ticks.overruns,
               node.spec().step_count());
  spdlog::info("loop latency state->command p50 {} us, p99 {} us, max {} us ({} samples)", us(latency.p50_s),
               us(latency.p99_s), us(latency.max_s), latency.count);
  spdlog::info("wake-up jitter p50 {} us, p99 {} us, max {} us (busy-wait tail {} us)", us(jitter.p50_s),
               us(jitter.p99_s), us(jitter.max_s), busy_wait.count() / 1000);
  spdlog::info("publishing the states p50 {} us, p99 {} us, max {} us", us(publish.p50_s), us(publish.p99_s),
               us(publish.max_s));
}

}  // namespace tf::plant
