// trustfly-plant: the 6-DoF plant service. It owns simulation time: in lockstep it
// publishes state k, waits for the command and the disturbance of step k (matched by
// sequence number), integrates one control period and publishes state k+1.
#include <fstream>

#include <spdlog/spdlog.h>

#include "tf/bridge/messages.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/sim/roles.hpp"

namespace {

using namespace tf;
using std::chrono::duration_cast;
using std::chrono::nanoseconds;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error(what);
}

int run(const service::CommonOptions& common, const std::string& trace_path) {
  const sim::ScenarioSpec spec = service::load_scenario_for(common);
  const std::uint64_t seed = service::run_seed(common, spec);
  dds::Participant participant({common.domain_id, common.dds_config});
  spdlog::info("scenario '{}' ({}), seed {}, {} steps of {} s, DDS domain {} ({})", spec.name, common.scenario_path,
               seed, spec.step_count(), spec.control_period_s, common.domain_id,
               dds::describe_config_choice({common.domain_id, common.dds_config}));
  service::Heartbeat heartbeat(participant, "plant", spec.vehicle_id);

  const auto qos = service::lockstep_qos();
  dds::Writer<trustfly_VehicleState> truth_writer(participant, dds::topic_spec("state_true"), qos);
  dds::Writer<trustfly_VehicleState> measured_writer(participant, dds::topic_spec("state_measured"), qos);
  dds::Reader<trustfly_ActuatorCommand> command_reader(participant, dds::topic_spec("actuator_command"), qos);
  dds::Reader<trustfly_DisturbanceWrench> wrench_reader(participant, dds::topic_spec("disturbance_wrench"), qos);

  // Volatile topics: state 0 must not go out before the peers listen.
  const auto timeout = duration_cast<nanoseconds>(std::chrono::duration<double>(spec.peer_timeout_s));
  require(truth_writer.wait_for_readers(1, timeout),
          "no reader of 'trustfly/state/true' (the disturbance service) appeared within the peer timeout");
  require(measured_writer.wait_for_readers(1, timeout),
          "no reader of 'trustfly/state/measured' (the controller) appeared within the peer timeout");
  require(command_reader.wait_for_writers(1, timeout),
          "no writer of 'trustfly/actuator/command' (the controller) appeared within the peer timeout");
  require(wrench_reader.wait_for_writers(1, timeout),
          "no writer of 'trustfly/disturbance/wrench' (the disturbance service) appeared within the peer timeout");
  heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, "lockstep");

  sim::PlantRole plant(spec, seed);
  std::vector<sim::StepRecord> rows;
  rows.reserve(spec.step_count() + 1);
  const auto wall_start = std::chrono::steady_clock::now();
  const std::uint64_t steps = spec.step_count();
  for (std::uint64_t k = 0; k <= steps; ++k) {
    const bridge::Stamp stamp{spec.vehicle_id, k, plant.time_s(), core::wall_time_ns()};
    truth_writer.write(bridge::to_message(stamp, plant.truth(), plant.truth_extras()));
    measured_writer.write(bridge::to_message(stamp, plant.measured(), plant.measured_extras()));
    heartbeat.set_progress(k, plant.time_s());
    sim::StepRecord row = sim::make_step_record(k, plant.time_s(), plant.truth(), plant.measured(), {});
    row.rotor_speed_radps = plant.plant().rotor_speed_radps();
    row.true_mass_kg = plant.plant().mass_kg();
    if (k == steps) {
      rows.push_back(row);
      break;
    }
    row.command = service::wait_for_step(command_reader, k, timeout,
                                         [](const trustfly_ActuatorCommand& m) { return bridge::actuator_command(m); });
    row.disturbance = service::wait_for_step(wrench_reader, k, timeout, [](const trustfly_DisturbanceWrench& m) {
                        return bridge::disturbance_wrench(m).total;
                      });
    plant.advance(row.command.rotor_speed_cmd_radps, row.disturbance);
    rows.push_back(std::move(row));
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  spdlog::info("scenario finished: {} steps in {:.3f} s wall ({:.0f} steps/s, {:.1f}x real time)", steps, wall_s,
               static_cast<double>(steps) / wall_s, spec.duration_s / wall_s);
  if (!trace_path.empty()) {
    std::ofstream out(trace_path);
    sim::write_exact_trace(out, rows);
    require(static_cast<bool>(out), "cannot write the trace to " + trace_path);
    spdlog::info("wrote the exact trace to {}", trace_path);
  }
  heartbeat.set_state(trustfly_SERVICE_STATE_FINISHED, "scenario ended");
  // Let the peers see the final state and heartbeat before the writers go away.
  truth_writer.wait_for_readers(0, std::chrono::seconds(0));
  dds_wait_for_acks(truth_writer.handle(), DDS_SECS(2));
  dds_wait_for_acks(measured_writer.handle(), DDS_SECS(2));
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
