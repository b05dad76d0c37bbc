// trustfly-plant: the 6-DoF plant service; it owns simulation time.
//  lockstep: publish state k, wait for the command and the disturbance of step k
//            (matched by sequence number), integrate one period, publish state k+1.
//  realtime: advance on the wall clock at the control rate, holding the newest command
//            and disturbance; count late commands, measure loop latency and wake-up jitter.
#include <time.h>

#include <fstream>
#include <thread>

#include <spdlog/spdlog.h>

#include "tf/bridge/messages.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/dds/matched.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/sim/roles.hpp"

namespace {

using namespace tf;
using std::chrono::duration_cast;
using std::chrono::nanoseconds;
using Clock = std::chrono::steady_clock;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error(what);
}

struct PlantEndpoints {
  PlantEndpoints(const dds::Participant& p, const dds::QosOverrides& qos)
      : truth(p, dds::topic_spec("state_true"), qos),
        measured(p, dds::topic_spec("state_measured"), qos),
        command(p, dds::topic_spec("actuator_command"), qos),
        wrench(p, dds::topic_spec("disturbance_wrench"), qos) {}

  void publish(const sim::PlantRole& plant, std::uint32_t vehicle_id) {
    const bridge::Stamp stamp{vehicle_id, plant.step(), plant.time_s(), core::wall_time_ns()};
    truth.write(bridge::to_message(stamp, plant.truth(), plant.truth_extras()));
    measured.write(bridge::to_message(stamp, plant.measured(), plant.measured_extras()));
  }

  // Volatile topics: state 0 must not go out before the peers listen. "Some reader is
  // matched" is not enough (a logger may be that reader): the participant that writes
  // the wrench must be among the readers of the true state, and the one that writes the
  // command among the readers of the measured state.
  void wait_for_peers(nanoseconds timeout) {
    require(command.wait_for_writers(1, timeout),
            "no writer of 'trustfly/actuator/command' (the controller) appeared within the peer timeout");
    require(wrench.wait_for_writers(1, timeout),
            "no writer of 'trustfly/disturbance/wrench' (the disturbance service) appeared within the peer timeout");
    const auto give_up = Clock::now() + timeout;
    auto listening = [&](const auto& writer, const auto& peer_reader) {
      return dds::includes_all(dds::matched_participants(writer.handle()),
                               dds::matched_participants(peer_reader.handle()));
    };
    while (!listening(truth, wrench)) {
      require(Clock::now() < give_up,
              "the disturbance service's reader of 'trustfly/state/true' did not appear within the peer timeout");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    while (!listening(measured, command)) {
      require(Clock::now() < give_up,
              "the controller's reader of 'trustfly/state/measured' did not appear within the peer timeout");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  dds::Writer<trustfly_VehicleState> truth;
  dds::Writer<trustfly_VehicleState> measured;
  dds::Reader<trustfly_ActuatorCommand> command;
  dds::Reader<trustfly_DisturbanceWrench> wrench;
};

sim::StepRecord record_of(const sim::PlantRole& plant) {
  sim::StepRecord row = sim::make_step_record(plant.step(), plant.time_s(), plant.truth(), plant.measured(), {});
  row.rotor_speed_radps = plant.plant().rotor_speed_radps();
  row.true_mass_kg = plant.plant().mass_kg();
  return row;
}

void run_lockstep(const sim::ScenarioSpec& spec, sim::PlantRole& plant, PlantEndpoints& io, nanoseconds timeout,
                  service::Heartbeat& heartbeat, std::vector<sim::StepRecord>& rows) {
  const std::uint64_t steps = spec.step_count();
  for (std::uint64_t k = 0; k <= steps; ++k) {
    io.publish(plant, spec.vehicle_id);
    heartbeat.set_progress(k, plant.time_s());
    sim::StepRecord row = record_of(plant);
    if (k == steps) {
      rows.push_back(row);
      break;
    }
    row.command = service::wait_for_step(io.command, k, timeout,
                                         [](const trustfly_ActuatorCommand& m) { return bridge::actuator_command(m); });
    row.disturbance = service::wait_for_step(io.wrench, k, timeout, [](const trustfly_DisturbanceWrench& m) {
      return bridge::disturbance_wrench(m).total;
    });
    plant.advance(row.command.rotor_speed_cmd_radps, row.disturbance);
    rows.push_back(std::move(row));
  }
}

struct RealtimeReport {
  std::uint64_t late_commands = 0;   // no command of step k by the tick of step k+1
  std::uint64_t missing_wrench = 0;  // same for the disturbance
  std::uint64_t overruns = 0;        // ticks that started more than one period late
  std::vector<double> loop_latency_s;  // state k published -> command k received
  std::vector<double> wakeup_jitter_s; // tick lateness
};

void sleep_until(Clock::time_point t) {
  const auto ns = duration_cast<nanoseconds>(t.time_since_epoch()).count();
  timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  // steady_clock is CLOCK_MONOTONIC on Linux/libstdc++.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR && !service::stop_requested()) {
  }
}

RealtimeReport run_realtime(const sim::ScenarioSpec& spec, sim::PlantRole& plant, PlantEndpoints& io,
                            service::Heartbeat& heartbeat, std::vector<sim::StepRecord>& rows) {
  RealtimeReport report;
  const auto period = duration_cast<nanoseconds>(std::chrono::duration<double>(spec.control_period_s));
  const std::uint64_t steps = spec.step_count();
  report.loop_latency_s.reserve(steps);
  report.wakeup_jitter_s.reserve(steps);
  bridge::ActuatorCommand held_command;
  held_command.rotor_speed_cmd_radps = plant.plant().rotor_speed_radps();  // until the first command
  dynamics::DisturbanceInput held_wrench;
  auto tick = Clock::now();
  for (std::uint64_t k = 0; k <= steps; ++k) {
    if (service::stop_requested()) throw std::runtime_error("stopped by signal");
    const auto published_at = Clock::now();
    io.publish(plant, spec.vehicle_id);
    heartbeat.set_progress(k, plant.time_s());
    sim::StepRecord row = record_of(plant);
    if (k == steps) {
      rows.push_back(row);
      break;
    }
    // Collect what arrives until the next tick; the newest command wins.
    const auto next_tick = tick + period;
    bool command_on_time = false, wrench_on_time = false;
    while (true) {
      io.command.take_each([&](const trustfly_ActuatorCommand& m, const dds_sample_info_t&) {
        held_command = bridge::actuator_command(m);
        if (m.step == k && !command_on_time) {
          command_on_time = true;
          report.loop_latency_s.push_back(std::chrono::duration<double>(Clock::now() - published_at).count());
        }
      });
      io.wrench.take_each([&](const trustfly_DisturbanceWrench& m, const dds_sample_info_t&) {
        held_wrench = bridge::disturbance_wrench(m).total;
        wrench_on_time = wrench_on_time || m.step == k;
      });
      const auto now = Clock::now();
      if (now >= next_tick || (command_on_time && wrench_on_time)) break;
      io.command.wait(std::min<nanoseconds>(next_tick - now, std::chrono::microseconds(200)));
    }
    if (!command_on_time) ++report.late_commands;
    if (!wrench_on_time) ++report.missing_wrench;
    row.command = held_command;
    row.disturbance = held_wrench;
    plant.advance(held_command.rotor_speed_cmd_radps, held_wrench);
    rows.push_back(std::move(row));

    sleep_until(next_tick);
    const auto woke = Clock::now();
    report.wakeup_jitter_s.push_back(std::chrono::duration<double>(woke - next_tick).count());
    if (woke - next_tick > period) {
      // Far behind (the process was stopped or starved): restart the schedule rather than
      // integrating a burst of steps to catch up.
      ++report.overruns;
      tick = woke;
    } else {
      tick = next_tick;
    }
  }
  return report;
}

int run(const service::CommonOptions& common, const std::string& trace_path) {
  const sim::ScenarioSpec spec = service::load_scenario_for(common);
  const std::uint64_t seed = service::run_seed(common, spec);
  dds::Participant participant({common.domain_id, common.dds_config});
  spdlog::info("scenario '{}' ({}), seed {}, {} steps of {} s, {} mode, DDS domain {} ({})", spec.name,
               common.scenario_path, seed, spec.step_count(), spec.control_period_s, common.mode, common.domain_id,
               dds::describe_config_choice({common.domain_id, common.dds_config}));
  service::Heartbeat heartbeat(participant, "plant", spec.vehicle_id);
  PlantEndpoints io(participant, service::stream_qos(common, spec));
  const auto timeout = duration_cast<nanoseconds>(std::chrono::duration<double>(spec.peer_timeout_s));
  io.wait_for_peers(timeout);
  heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, common.mode);

  sim::PlantRole plant(spec, seed);
  std::vector<sim::StepRecord> rows;
  rows.reserve(spec.step_count() + 1);
  const auto wall_start = Clock::now();
  const std::uint64_t steps = spec.step_count();
  if (common.mode == "realtime") {
    const auto r = run_realtime(spec, plant, io, heartbeat, rows);
    const auto latency = service::latency_stats(r.loop_latency_s);
    const auto jitter = service::latency_stats(r.wakeup_jitter_s);
    spdlog::info("real time at {:.0f} Hz: {} late commands, {} missing disturbances, {} overruns of {} steps",
                 1.0 / spec.control_period_s, r.late_commands, r.missing_wrench, r.overruns, steps);
    spdlog::info("loop latency state->command p50 {:.1f} us, p99 {:.1f} us, max {:.1f} us ({} samples)",
                 latency.p50_s * 1e6, latency.p99_s * 1e6, latency.max_s * 1e6, latency.count);
    spdlog::info("wake-up jitter p50 {:.1f} us, p99 {:.1f} us, max {:.1f} us", jitter.p50_s * 1e6,
                 jitter.p99_s * 1e6, jitter.max_s * 1e6);
  } else {
    run_lockstep(spec, plant, io, timeout, heartbeat, rows);
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  spdlog::info("scenario finished: {} steps in {:.3f} s wall ({:.0f} steps/s, {:.1f}x real time)", steps, wall_s,
               static_cast<double>(steps) / wall_s, spec.duration_s / wall_s);
  if (!trace_path.empty()) {
    std::ofstream out(trace_path);
    sim::write_exact_trace(out, rows);
    require(static_cast<bool>(out), "cannot write the trace to " + trace_path);
    spdlog::info("wrote the exact trace to {}", trace_path);
  }
  heartbeat.set_state(trustfly_SERVICE_STATE_FINISHED, "scenario ended");
  // Let the peers see the final state before the writers go away.
  dds_wait_for_acks(io.truth.handle(), DDS_SECS(2));
  dds_wait_for_acks(io.measured.handle(), DDS_SECS(2));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-plant: 6-DoF quadrotor plant service (owns simulation time)", "trustfly-plant"};
  tf::service::CommonOptions common;
  tf::service::add_common_options(app, common);
  std::string trace_path;
  app.add_option("--trace", trace_path, "write the exact (hex-float) trace of the run to this file");
  CLI11_PARSE(app, argc, argv);
  tf::core::init_logging("plant", common.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("plant", [&] { return run(common, trace_path); });
}
