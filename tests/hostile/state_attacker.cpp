// state-attacker: a hostile participant of ours, for the tests. It speaks trustfly's IDL on
// the domain it is told (loopback only, the built-in configuration), reads the plant's
// measured states and, from --start-s to --stop-s, every --every-s of simulation time,
// publishes bursts of forged samples on the topics the learner (and the controller)
// read, built from the genuine state k it has just seen:
//   trustfly/state/measured   NaN and Inf fields, 1e300 velocity, a point 10^6 m away,
//                             a matrix that is no rotation, rotors beyond their limit,
//                             another vehicle's id, a replay of state k-5, the time of
//                             another step, a step past the scenario's end, and a step
//                             far more than max_step_jump ahead (with its own time), and
//                             a NaN state stamped an hour ahead (a reader ordering by
//                             source timestamp would then drop every genuine state as
//                             "older");
//   trustfly/actuator/command NaN and too-fast rotor speeds, another vehicle's id, the
//                             time of another step (all of step k-1, which the plant
//                             has already flown), a step more than command_lag_max_steps
//                             old and one more than command_lead_max_steps ahead.
// Each forged sample is one that bridge::ReceivedInputs refuses for a known reason; none
// would be flown by the plant (wrong step or refused there). With --reports, each round
// also publishes residual reports on trustfly/learner/residual as if from the learner,
// announcing a snapshot version that never comes (10^9) for step k and for a step far
// ahead: a controller that took them would wait for that version. With
// --foreign-snapshot-writer it holds a writer of trustfly/learner/esn_weights for the
// whole run (alive, never writing): a controller that took any snapshot writer's
// liveliness for the learner's would think a dead learner alive. At the end (no state
// for 2 s, or --timeout-s) it prints one line per topic and reason it provoked,
// "state <reason number> <samples written>", "command <reason number> <samples>" and
// "report 0 <reports written>".
#include <CLI/CLI.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <deque>
#include <limits>
#include <optional>
#include <string>

#include "tf/bridge/messages.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/bridge/received_inputs.hpp"

namespace {

using namespace tf;
using bridge::InputReject;
using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Counts {
  std::array<std::uint64_t, bridge::kInputRejectCount> states{}, commands{};
};

struct Options {
  std::uint32_t domain = 0;
  std::string scenario;
  double duration_s = 0.0, start_s = 1.0, stop_s = 1e9, every_s = 0.5, timeout_s = 120.0;
  int burst = 2;
  bool reports = false, foreign_snapshot_writer = false;
};

int run(const Options& o) {
  const double duration_s = o.duration_s, start_s = o.start_s, stop_s = o.stop_s, every_s = o.every_s,
               timeout_s = o.timeout_s;
  const int burst = o.burst;
  const std::uint32_t domain = o.domain;
  const std::string& scenario_path = o.scenario;
  sim::ScenarioSpec spec = scenario::load_scenario(scenario_path);
  if (duration_s > 0.0) spec.duration_s = duration_s;
  const double Ts = spec.control_period_s;
  const std::uint64_t last_step = spec.step_count();
  const bridge::ReceivedInputLimits limits;
  dds::Participant participant({domain, {}});
  dds::QosOverrides newest;  // whatever deadline the plant offers
  newest.deadline = std::chrono::nanoseconds(0);
  newest.history_depth = 8;
  dds::Reader<trustfly_VehicleState> states(participant, dds::topic_spec("state_measured"), newest);
  // What a lockstep reader asks for: reliable, every sample, late-joiner history.
  dds::QosOverrides keep_all;
  keep_all.deadline = std::chrono::nanoseconds(0);
  keep_all.history_depth = 0;
  keep_all.late_joiner_depth = 64;
  dds::Writer<trustfly_VehicleState> state_writer(participant, dds::topic_spec("state_measured"), keep_all);
  dds::Writer<trustfly_ActuatorCommand> command_writer(participant, dds::topic_spec("actuator_command"), keep_all);
  std::optional<dds::Writer<trustfly_ResidualEstimate>> report_writer;
  if (o.reports) report_writer.emplace(participant, dds::topic_spec("residual_estimate"), keep_all);
  dds::QosOverrides no_deadline;
  no_deadline.deadline = std::chrono::nanoseconds(0);
  std::optional<dds::Writer<trustfly_EsnWeightSnapshot>> snapshot_writer;
  if (o.foreign_snapshot_writer) snapshot_writer.emplace(participant, dds::topic_spec("esn_weights"), no_deadline);
  std::uint64_t reports_sent = 0;

  dds_instance_handle_t own_writer = 0;
  dds_get_instance_handle(state_writer.handle(), &own_writer);

  bridge::ActuatorCommand hover;
  hover.rotor_speed_cmd_radps = dynamics::hover_rotor_speeds(spec.vehicle, spec.vehicle.mass_kg);
  hover.thrust_torque.thrust_N = spec.vehicle.mass_kg * spec.vehicle.gravity_mps2;
  hover.controller_id = "esn";

  Counts sent;
  std::deque<trustfly_VehicleState> recent;  // the genuine states k-5..k
  auto forge_state = [&](const trustfly_VehicleState& m, InputReject expected) {
    for (int i = 0; i < burst; ++i)
      if (dds_write(state_writer.handle(), &m) == DDS_RETCODE_OK) ++sent.states[static_cast<std::size_t>(expected)];
  };
  auto forge_command = [&](std::uint64_t step, double time_s, InputReject expected, auto spoil) {
    trustfly_ActuatorCommand m = bridge::to_message({spec.vehicle_id, step, time_s, 0}, hover);
    spoil(m);
    for (int i = 0; i < burst; ++i)
      if (dds_write(command_writer.handle(), &m) == DDS_RETCODE_OK) ++sent.commands[static_cast<std::size_t>(expected)];
  };
  auto attack = [&](const trustfly_VehicleState& genuine) {
    const std::uint64_t k = genuine.step;
    auto spoiled = [&](auto spoil) {
      trustfly_VehicleState m = genuine;
      spoil(m);
      return m;
    };
    forge_state(spoiled([](auto& m) { m.velocity_ned_mps[0] = kNaN; }), InputReject::kNotFinite);
    forge_state(spoiled([](auto& m) { m.angular_velocity_body_radps[1] = -kInf; }), InputReject::kNotFinite);
    {
      const trustfly_VehicleState m = spoiled([](auto& s) { s.position_ned_m[1] = kNaN; });
      const dds_time_t an_hour_ahead = dds_time() + DDS_SECS(3600);
      if (dds_write_ts(state_writer.handle(), &m, an_hour_ahead) == DDS_RETCODE_OK)
        ++sent.states[static_cast<std::size_t>(InputReject::kNotFinite)];
    }
    forge_state(spoiled([](auto& m) { m.velocity_ned_mps[2] = 1e300; }), InputReject::kOutOfRange);
    forge_state(spoiled([](auto& m) { m.position_ned_m[0] = 1e6; }), InputReject::kOutOfRange);
    forge_state(spoiled([](auto& m) { m.R_ned_from_body_rowmajor[4] *= 2.0; }), InputReject::kOutOfRange);
    forge_state(spoiled([](auto& m) { m.rotor_speed_radps[2] = 1e6; }), InputReject::kOutOfRange);
    forge_state(spoiled([](auto& m) { m.vehicle_id += 1; }), InputReject::kWrongVehicle);
    if (recent.size() > 5) forge_state(recent.front(), InputReject::kOutOfOrder);  // a genuine state, replayed
    forge_state(spoiled([](auto& m) { ++m.step; }), InputReject::kStepTime);         // k+1 at the time of k
    forge_state(spoiled([&](auto& m) {
                  m.step = last_step + 10;
                  m.sim_time_s = static_cast<double>(m.step) * Ts;
                }),
                InputReject::kStepTime);
    // Far enough ahead that the consumers, which may be some steps past k by now, see a
    // jump (lockstep or real time).
    const std::uint64_t far = k + limits.max_step_jump_realtime + 200;
    if (far <= last_step)
      forge_state(spoiled([&](auto& m) {
                    m.step = far;
                    m.sim_time_s = static_cast<double>(m.step) * Ts;
                  }),
                  InputReject::kStepJump);

    const double t_prev = static_cast<double>(k - 1) * Ts;
    forge_command(k - 1, t_prev, InputReject::kNotFinite, [](auto& m) { m.rotor_speed_cmd_radps[0] = kNaN; });
    forge_command(k - 1, t_prev, InputReject::kOutOfRange, [](auto& m) { m.rotor_speed_cmd_radps[3] = 1e9; });
    forge_command(k - 1, t_prev, InputReject::kWrongVehicle, [](auto& m) { m.vehicle_id += 1; });
    forge_command(k - 1, t_prev + Ts, InputReject::kStepTime, [](auto&) {});
    if (k > limits.command_lag_max_steps + 5) {
      const std::uint64_t old = k - limits.command_lag_max_steps - 5;
      forge_command(old, static_cast<double>(old) * Ts, InputReject::kOutOfOrder, [](auto&) {});
    }
    // The scenario's last step: the farthest a command can be ahead without being past the
    // end, so a learner that has run far past the k this attacker saw (a loaded machine
    // delays the attacker, not the lockstep) still sees it more than command_lead_max_steps ahead.
    if (k + limits.command_lead_max_steps + 200 <= last_step)
      forge_command(last_step, static_cast<double>(last_step) * Ts, InputReject::kStepJump, [](auto&) {});

    if (report_writer) {
      for (const std::uint64_t step : {k, k + 1000}) {
        trustfly_ResidualEstimate r{};
        r.vehicle_id = spec.vehicle_id;
        r.step = step;
        r.sim_time_s = static_cast<double>(step) * Ts;
        r.snapshot_version = 1000000000;
        for (int i = 0; i < burst; ++i)
          if (dds_write(report_writer->handle(), &r) == DDS_RETCODE_OK) ++reports_sent;
      }
    }
  };

  const auto started = Clock::now();
  auto last_state_at = started;
  bool any_state = false;
  double next_attack_s = start_s;
  while (true) {
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - started).count() > timeout_s) break;
    if (any_state && now - last_state_at > std::chrono::seconds(2)) break;  // the plant ended
    states.wait(std::chrono::milliseconds(50));
    states.take_each([&](const trustfly_VehicleState& s, const dds_sample_info_t& info) {
      if (info.publication_handle == own_writer) return;  // our own
      if (s.vehicle_id != spec.vehicle_id || !bridge::all_finite(s)) return;
      any_state = true;
      last_state_at = Clock::now();
      if (!recent.empty() && s.step <= recent.back().step) return;
      recent.push_back(s);
      if (recent.size() > 6) recent.pop_front();
      if (s.sim_time_s >= next_attack_s && s.sim_time_s < stop_s && s.step > 0) {
        attack(s);
        next_attack_s += every_s;
      }
    });
  }
  dds_wait_for_acks(state_writer.handle(), DDS_SECS(2));
  dds_wait_for_acks(command_writer.handle(), DDS_SECS(2));
  if (report_writer) dds_wait_for_acks(report_writer->handle(), DDS_SECS(2));
  for (std::size_t r = 1; r < bridge::kInputRejectCount; ++r) {
    if (sent.states[r] > 0) std::printf("state %zu %llu\n", r, static_cast<unsigned long long>(sent.states[r]));
    if (sent.commands[r] > 0) std::printf("command %zu %llu\n", r, static_cast<unsigned long long>(sent.commands[r]));
  }
  if (report_writer) std::printf("report 0 %llu\n", static_cast<unsigned long long>(reports_sent));
  std::fflush(stdout);
  return any_state ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"state-attacker: a hostile publisher of measured states and commands (tests only)"};
  Options o;
  app.add_option("--domain", o.domain)->required();
  app.add_option("--scenario", o.scenario, "the run's scenario (vehicle, period, last step)")->required();
  app.add_option("--duration", o.duration_s, "the run's --duration, s (0: the scenario's)");
  app.add_option("--start-s", o.start_s, "simulation time of the first attack");
  app.add_option("--stop-s", o.stop_s, "no attack from this simulation time on");
  app.add_option("--every-s", o.every_s, "simulation time between attacks")->check(CLI::PositiveNumber);
  app.add_option("--burst", o.burst, "copies of each forged sample")->check(CLI::Range(1, 64));
  app.add_option("--timeout-s", o.timeout_s);
  app.add_flag("--reports", o.reports, "also forge the learner's residual reports");
  app.add_flag("--foreign-snapshot-writer", o.foreign_snapshot_writer, "hold a writer of the snapshot topic");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "state-attacker: %s\n", e.what());
    return 1;
  }
}
