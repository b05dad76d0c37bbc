// trustfly-plant: the 6-DoF plant service; it owns simulation time.
//  lockstep: publish state k, wait for the command and the disturbance of step k
//            (matched by sequence number), integrate one period, publish state k+1;
//  realtime: advance on the wall clock at the control rate, holding the newest command
//            and disturbance (realtime.cpp).
// A command or disturbance the plant cannot use (bridge::PlantInputs) is refused, counted
// (log and heartbeat detail) and treated as lost; a crash (a touch-down too fast or too
// tilted) is logged when it happens and reported in the FINISHED heartbeat.
#include <optional>

#include <spdlog/spdlog.h>

#include "endpoints.hpp"
#include "input_watch.hpp"
#include "realtime.hpp"
#include "trace_stream.hpp"
#include "tf/core/logging.hpp"
#include "tf/service/node.hpp"

namespace {

using namespace tf;
using Clock = std::chrono::steady_clock;

struct Options {
  std::string trace_path;
  std::chrono::nanoseconds busy_wait{0};
  std::vector<std::string> recorders;
  bool in_listener = true;
};

// One lockstep step: once the command and the wrench of step k are in, integrate and
// publish state k+1. Inputs of other steps are dropped.
void run_lockstep(service::Node& node, sim::PlantRole& plant, plant::PlantEndpoints& io, plant::InputWatch& watch,
                  plant::TraceStream& trace) {
  const std::uint64_t steps = node.spec().step_count();
  bool done = false;
  sim::StepRecord row;
  std::optional<bridge::ActuatorCommand> command;
  std::optional<dynamics::DisturbanceInput> wrench;
  auto published_at = Clock::now();
  auto publish = [&] {  // state plant.step()
    io.publish(plant, node);
    published_at = Clock::now();
    node.progress(plant.step(), plant.time_s());
    row = plant::record_of(plant);
    if (plant.step() == steps) {
      trace.write(row);
      done = true;
    }
  };
  service::Node::Steps role;
  role.step = [&](bool) {
    while (!done && !node.writes_pending()) {
      const std::uint64_t k = plant.step();
      io.command.take_each([&](const trustfly_ActuatorCommand& m, const dds_sample_info_t&) {
        if (m.step == k && !command && watch.accept(m)) command = bridge::actuator_command(m);
      });
      io.wrench.take_each([&](const trustfly_DisturbanceWrench& m, const dds_sample_info_t&) {
        if (m.step == k && !wrench && watch.accept(m)) wrench = bridge::disturbance_total(m);
      });
      if (!command || !wrench) break;
      row.command = *command;
      row.disturbance = *wrench;
      plant.advance(row.command.rotor_speed_cmd_radps, row.disturbance);
      watch.after_step(plant);
      trace.write(row);
      command.reset();
      wrench.reset();
      publish();
    }
  };
  role.done = [&] { return done; };
  role.watch = [&](bool) {
    if (Clock::now() - published_at > node.peer_timeout()) {
      const std::string topic = !command ? "trustfly/actuator/command" : "trustfly/disturbance/wrench";
      throw std::runtime_error("no sample for step " + std::to_string(plant.step()) + " on topic '" + topic +
                               "' within " + std::to_string(node.spec().peer_timeout_s) +
                               " s (is its publisher running?)");
    }
    return true;
  };
  node.wake_on(io.command);
  node.wake_on(io.wrench);
  node.run_steps(std::move(role), publish);  // state 0 first: nothing can answer it earlier
}

int run(const service::CommonOptions& common, const Options& options) {
  service::Node node(common, "plant", options.in_listener);
  const sim::ScenarioSpec& spec = node.spec();
  spdlog::info("scenario '{}' ({}), seed {}, {} steps of {} s, {} mode, DDS domain {} ({})", spec.name,
               common.scenario_path, node.seed(), spec.step_count(), spec.control_period_s, common.mode,
               common.domain_id, dds::describe_config_choice(service::participant_options(common)));
  plant::PlantEndpoints io(node);
  io.wait_for_peers(node, options.recorders);
  node.running();

  // With state_source: estimated the filter runs in trustfly-estimator.
  sim::PlantRole plant(spec, node.seed(),
                       io.samples ? sim::EstimatorPlacement::kExternal : sim::EstimatorPlacement::kInPlant);
  plant::InputWatch watch(node);
  plant::TraceStream trace(options.trace_path);
  const auto wall_start = Clock::now();
  std::string finished = "scenario ended";
  if (node.realtime()) {
    service::lock_memory();
    plant::RealtimeReport report;
    plant::run_realtime(node, plant, io, watch, trace, options.busy_wait, report);
    plant::log_realtime(node, report, options.busy_wait);
    finished = plant::realtime_detail(report, node.tick_stats());
  } else {
    run_lockstep(node, plant, io, watch, trace);
  }
  // The FINISHED heartbeat says how the run ended for the vehicle (`trustfly up` prints it).
  if (const auto& crash = plant.plant().crash()) finished = sim::crash_text(*crash) + "; " + finished;
  finished += watch.refusals();
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  spdlog::info("scenario finished: {} steps in {:.3f} s wall ({:.0f} steps/s, {:.1f}x real time)", spec.step_count(),
               wall_s, static_cast<double>(spec.step_count()) / wall_s, spec.duration_s / wall_s);
  trace.finish();
  // The peers see the final state first.
  if (io.samples) {
    node.finish(finished, io.truth, *io.samples);
  } else {
    node.finish(finished, io.truth, io.measured);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-plant: 6-DoF quadrotor plant service (owns simulation time)", "trustfly-plant"};
  tf::service::CommonOptions common;
  tf::service::add_common_options(app, common, "plant");
  Options options;
  app.add_option("--trace", options.trace_path, "write the exact (hex-float) trace of the run to this file");
  double busy_wait_us = 0.0;
  app.add_option("--busy-wait-us", busy_wait_us,
                 "real time: sleep until this long before each tick, then spin on the clock (0: sleep only)")
      ->check(CLI::Range(0.0, 500.0))
      ->capture_default_str();
  app.add_option("--wait-for-recorders", options.recorders,
                 "service names (e.g. logger) whose participants must read both state topics before state 0, "
                 "so a recording holds the run from its first step")
      ->delimiter(',');
  app.add_option("--answer-in-listener", options.in_listener,
                 "lockstep: integrate and publish on Cyclone's receive thread when both inputs of a step are in "
                 "(one wake-up less per step); false: on the main thread")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  options.busy_wait = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double, std::micro>(busy_wait_us));
  tf::core::init_logging("plant", common.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("plant", [&] { return run(common, options); });
}
