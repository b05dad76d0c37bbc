// trustfly-controller: answers each measured state with the actuator command of the same
// step (lockstep), and publishes its status. An external reference on
// trustfly/reference/setpoint, once present, takes over from the scenario trajectory.
#include <spdlog/spdlog.h>

#include "tf/bridge/messages.hpp"
#include "tf/bridge/reference.hpp"
#include "tf/control/failsafe.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/sim/roles.hpp"

namespace {

using namespace tf;

trustfly_ControllerStatus status_message(const bridge::Stamp& stamp, const sim::ControllerRole& role,
                                         const bridge::ActuatorCommand& command, bool external) {
  trustfly_ControllerStatus m{};
  bridge::write_stamp(stamp, m);
  bridge::copy_bounded(role.name(), m.controller_id, "ControllerStatus.controller_id");
  m.mode = command.mode;
  m.external_reference_active = external;
  m.thrust_saturated = role.allocation().thrust_clamped;
  m.torque_saturated = role.allocation().roll_pitch_scale < 1.0 || role.allocation().yaw_scale < 1.0;
  if (const auto* s = role.status()) {
    for (int i = 0; i < 3; ++i) {
      m.position_error_ned_m[i] = s->position_error_ned_m[i];
      m.velocity_error_ned_mps[i] = s->velocity_error_ned_mps[i];
      m.attitude_error_rad[i] = s->attitude_error_rad[i];
      m.angular_velocity_error_body_radps[i] = s->angular_velocity_error_body_radps[i];
    }
    m.mass_estimate_kg = s->mass_estimate_kg;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m.inertia_estimate_kgm2_rowmajor[3 * r + c] = s->inertia_estimate_kgm2(r, c);
  }
  return m;
}

int run(const service::CommonOptions& common, const std::string& controller_name) {
  const sim::ScenarioSpec spec = service::load_scenario_for(common);
  const std::string name = controller_name.empty() ? spec.controllers.default_controller : controller_name;
  const bool realtime = common.mode == "realtime";
  dds::Participant participant({common.domain_id, common.dds_config});
  service::Heartbeat heartbeat(participant, "controller", spec.vehicle_id);
  const auto qos = service::stream_qos(common, spec);
  dds::Reader<trustfly_VehicleState> state_reader(participant, dds::topic_spec("state_measured"), qos);
  dds::Writer<trustfly_ActuatorCommand> command_writer(participant, dds::topic_spec("actuator_command"), qos);
  dds::Writer<trustfly_ControllerStatus> status_writer(participant, dds::topic_spec("controller_status"),
                                                       service::lockstep_qos());
  dds::Reader<trustfly_ReferenceSetpoint> reference_reader(participant, dds::topic_spec("reference_setpoint"));
  sim::ControllerRole control(spec, name);
  control::Failsafe failsafe(control::FailsafeParams{});
  spdlog::info("scenario '{}', controller {}, {} mode, DDS domain {}", spec.name, name, common.mode, common.domain_id);
  heartbeat.set_state(trustfly_SERVICE_STATE_READY, "waiting for the plant");

  const auto timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(spec.peer_timeout_s + 5.0));
  // Real time: a state older than this is a missed deadline (the QoS deadline of the
  // state topic reports the same; whichever is seen first triggers the failsafe).
  const auto state_deadline = qos.deadline.value_or(std::chrono::nanoseconds(0));
  const std::uint64_t last_step = spec.step_count();
  std::optional<trajectory::ReferencePoint> external;
  std::uint64_t next_step = 0;
  std::uint32_t deadline_misses = 0;
  std::optional<trustfly_VehicleState> last_state;
  auto last_sample = std::chrono::steady_clock::now();
  const auto run_start = last_sample;

  auto now_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count(); };
  auto publish = [&](const trustfly_VehicleState& m, double sim_time_s) {
    const double t_wall = now_s();
    const trajectory::ReferencePoint* ref = external ? &*external : nullptr;
    trajectory::ReferencePoint failsafe_ref;
    if (failsafe.active()) {
      failsafe_ref = failsafe.reference(t_wall);
      ref = &failsafe_ref;
    }
    bridge::ActuatorCommand command = control.compute(sim_time_s, bridge::rigid_body_state(m), ref);
    if (failsafe.active()) {
      command.mode = failsafe.phase(t_wall) == control::FailsafePhase::kLevel ? trustfly_CONTROL_MODE_FAILSAFE_LEVEL
                                                                               : trustfly_CONTROL_MODE_FAILSAFE_DESCENT;
    }
    const bridge::Stamp stamp{m.vehicle_id, m.step, sim_time_s, core::wall_time_ns()};
    command_writer.write(bridge::to_message(stamp, command));
    auto status = status_message(stamp, control, command, external.has_value());
    status.deadline_misses = deadline_misses;
    status_writer.write(status);
  };

  while (next_step <= last_step) {
    if (service::stop_requested()) throw std::runtime_error("stopped by signal");
    const auto wait_for = realtime ? std::chrono::duration_cast<std::chrono::nanoseconds>(
                                         std::chrono::duration<double>(spec.control_period_s))
                                   : std::chrono::nanoseconds(std::chrono::milliseconds(100));
    const bool got = state_reader.wait(wait_for);
    if (realtime && last_state) {
      const auto missed = state_reader.deadline_missed_status();
      const bool late = std::chrono::steady_clock::now() - last_sample > state_deadline;
      if (missed.total_count_change > 0 || (late && !got)) {
        deadline_misses += missed.total_count_change > 0 ? static_cast<std::uint32_t>(missed.total_count_change) : 1u;
        if (!failsafe.active()) {
          spdlog::warn("measured state missed its deadline ({} ms): failsafe (level, hover thrust, then descent)",
                       std::chrono::duration<double, std::milli>(state_deadline).count());
          heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, "failsafe: measured state missed its deadline");
        }
        failsafe.trigger(now_s(), bridge::rigid_body_state(*last_state));
      }
      if (!got && failsafe.active()) {
        // No input: keep flying the failsafe from the last state, at the control rate.
        // Simulation time does not advance without states (dt = 0: no adaptation).
        publish(*last_state, last_state->sim_time_s);
        continue;
      }
    }
    if (!got) {
      if (std::chrono::steady_clock::now() - last_sample > timeout)
        throw std::runtime_error("no sample on topic 'trustfly/state/measured' (the plant) for " +
                                 std::to_string(spec.peer_timeout_s + 5.0) + " s");
      continue;
    }
    last_sample = std::chrono::steady_clock::now();
    reference_reader.take_each([&](const trustfly_ReferenceSetpoint& r, const dds_sample_info_t&) {
      if (!external) spdlog::info("external reference received: it takes over from the scenario trajectory");
      external = bridge::reference_point(r);
    });
    state_reader.take_each([&](const trustfly_VehicleState& m, const dds_sample_info_t&) {
      last_state = m;
      if (realtime) {
        const bool was_active = failsafe.active();
        failsafe.input_on_time(now_s());
        if (was_active && !failsafe.active()) {
          spdlog::info("measured state back on time: failsafe ended");
          heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, "realtime");
        }
      }
      publish(m, m.sim_time_s);
      heartbeat.set_progress(m.step, m.sim_time_s);
      if (next_step == 0) heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, common.mode);
      next_step = m.step + 1;
    });
  }
  dds_wait_for_acks(command_writer.handle(), DDS_SECS(2));
  heartbeat.set_state(trustfly_SERVICE_STATE_FINISHED, "scenario ended");
  spdlog::info("answered {} states; {} deadline misses; scenario ended", next_step, deadline_misses);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-controller: flight controller service", "trustfly-controller"};
  tf::service::CommonOptions common;
  tf::service::add_common_options(app, common);
  std::string controller;
  app.add_option("--controller", controller, "none, nominal, adaptive or logmap (default: the scenario's)");
  CLI11_PARSE(app, argc, argv);
  tf::core::init_logging("controller", common.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("controller", [&] { return run(common, controller); });
}
