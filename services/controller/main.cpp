// trustfly-controller: answers each measured state with the actuator command of the same
// step (lockstep), and publishes its status. An external reference on
// trustfly/reference/setpoint, once present, takes over from the scenario trajectory.
//
// The learning controllers (`esn`, `adaptive+esn`) take their readout from a
// trustfly-learner by default (--learner async|sync; `embedded` trains in process):
//   async  before each step, the newest snapshot that has arrived is checked and, if
//          valid, adopted (the distributed default);
//   sync   lockstep only: before command k the controller waits for the learner's report
//          of state k and the snapshot it announces (trained through k-1), so the run is
//          the embedded one bit for bit. The learner sees every state and command
//          from step 0 on however late its readers match (the lockstep streams are
//          transient-local, see service::lockstep_qos); the controller only checks for
//          the learner's READY heartbeat before its first command.
// When the learner is lost (liveliness of its snapshots, silence in real time, a vain
// synchronous wait) or its weights go stale, the base law flies alone; the status says so
// (snapshot_version_applied 0) and so do the heartbeat and the log.
//
// Nothing from the wire is trusted: an external setpoint goes through the scenario's
// reference envelope (sim::ExternalReference: refused ones are counted with their reason
// in the status and logged, the last valid reference is kept, a stream of them ends in
// the failsafe), a measured state with a non-finite field is answered with the previous
// command, and no command of the law that is not finite and within the rotor limits is
// sent (sim::ControllerRole).
#include <spdlog/spdlog.h>

#include <optional>

#include "learner_adoption.hpp"
#include "residual_reports.hpp"
#include "learner_link.hpp"
#include "snapshot_receiver.hpp"
#include "wire_limits.hpp"
#include "tf/bridge/messages.hpp"
#include "tf/bridge/reference.hpp"
#include "tf/bridge/snapshot.hpp"
#include "tf/control/failsafe.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/dds/ordered_writes.hpp"
#include "tf/service/listener_steps.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/service/step_messages.hpp"
#include "tf/sim/external_reference.hpp"
#include "tf/sim/latency_histogram.hpp"
#include "tf/sim/received_inputs.hpp"
#include "tf/sim/roles.hpp"

namespace {

using namespace tf;
using Clock = std::chrono::steady_clock;

struct LearnerOptions {
  std::string mode = "async";       ///< async | sync | embedded
  std::uint64_t silence_steps = 1;  ///< real time: reports may lag this many steps
  /// Lockstep: answer on the receive thread (see run()); unset: with a learner process.
  std::optional<bool> answer_in_listener;
};

int run(const service::CommonOptions& common, const std::string& controller_name, const LearnerOptions& lopt) {
  const sim::ScenarioSpec spec = service::load_scenario_for(common);
  const std::uint64_t seed = service::run_seed(common, spec);
  const std::string name = controller_name.empty() ? spec.controllers.default_controller : controller_name;
  const bool realtime = common.mode == "realtime";
  const bool learns = name == "esn" || name == "adaptive+esn";
  const bool external_learner = learns && lopt.mode != "embedded";
  const bool sync = external_learner && lopt.mode == "sync";
  if (sync && realtime) throw std::invalid_argument("--learner sync needs --mode lockstep (real time cannot wait)");

  // Lockstep: answer each state in a data-available listener, on Cyclone's receive
  // thread (see below); its writers must then never block (dds::OrderedWrites).
  // Measured (bench/lockstep): with a learner process on the controller's core the
  // listener is faster (ESN async 8,900-10,200 vs 7,000-7,300 steps/s, sync 6,100-6,400
  // vs 5,400-5,500); a controller alone on its core is faster on its main thread (3
  // processes: 14,500-15,100 vs 6,600-11,300 steps/s). Not explained; hence the default.
  const bool in_listener = !realtime && lopt.answer_in_listener.value_or(external_learner);
  dds::Participant participant(controller::participant_options(common, spec, name, seed));
  service::Heartbeat heartbeat(participant, "controller", spec.vehicle_id);
  const auto qos = service::stream_qos(common, spec);
  auto command_qos = qos;
  auto status_qos = service::lockstep_qos();
  if (in_listener) command_qos.max_blocking = status_qos.max_blocking = dds::kNeverBlock;
  dds::Reader<trustfly_VehicleState> state_reader(participant, dds::topic_spec("state_measured"), qos);
  dds::Writer<trustfly_ActuatorCommand> command_writer(participant, dds::topic_spec("actuator_command"), command_qos);
  dds::Writer<trustfly_ControllerStatus> status_writer(participant, dds::topic_spec("controller_status"), status_qos);
  // Deeper than the table's 4: every setpoint of a burst is checked and counted (memory
  // stays bounded: 64 samples of 300 bytes).
  dds::QosOverrides reference_qos;
  reference_qos.history_depth = 64;
  dds::Reader<trustfly_ReferenceSetpoint> reference_reader(participant, dds::topic_spec("reference_setpoint"),
                                                           reference_qos);
  sim::ControllerRole control(spec, name, seed,
                              external_learner ? sim::LearnerPlacement::kExternal : sim::LearnerPlacement::kInProcess);
  sim::LearningController* learning = control.learning();
  control::Failsafe failsafe(control::FailsafeParams{});
  sim::ExternalReference external(spec.reference_envelope, spec.vehicle_id, spec.control_period_s);

  // The learner's streams, with the QoS its writers use (trustfly-learner).
  std::optional<controller::SnapshotReceiver> snapshots;
  std::optional<controller::LearnerAdoption> adoption;  // whose snapshots are genuine
  std::optional<controller::ResidualReports> residuals;  // the adopted learner's only
  controller::LearnerLink link(realtime ? lopt.silence_steps : 0);
  if (external_learner) {
    dds::QosOverrides weights_qos, residual_qos = service::lockstep_qos();
    if (realtime) {
      residual_qos.deadline.reset();
      residual_qos.history_depth.reset();
    } else {
      weights_qos.deadline = std::chrono::nanoseconds(0);
    }
    const auto& lr = learning->compensator().local_readout();
    snapshots.emplace(participant, weights_qos, lr.feature_count, lr.output_count);
    adoption.emplace(participant, spec.vehicle_id);
    // The residual reports tell a synchronous controller what to wait for, and a real-time
    // one whether the learner keeps up (LearnerLink). An asynchronous lockstep controller
    // uses neither (the learner's liveliness is the snapshot writer's), so it does not
    // subscribe: one sample per step less to receive on the controller's core.
    if (sync || realtime) residuals.emplace(participant, residual_qos);
  }
  spdlog::info("scenario '{}', controller {}{}, {} mode, DDS domain {}", spec.name, name,
               learns ? " (learner: " + lopt.mode + ")" : std::string(), common.mode, common.domain_id);

  const auto timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(spec.peer_timeout_s + 5.0));
  // The lockstep streams are transient-local (service::lockstep_qos): whoever matches
  // late, the plant, the learner or we, still gets the first steps, so no start-up order
  // needs a settling delay. Synchronous mode checks that the learner is there before the
  // first command, so that a missing learner is an error and not a silent fallback.
  if (sync) {
    heartbeat.set_state(trustfly_SERVICE_STATE_READY, "waiting for the learner");
    dds::Reader<trustfly_ServiceHeartbeat> heartbeats(participant, dds::topic_spec("heartbeat"));
    bool ready = false;
    const auto give_up = Clock::now() + timeout;
    while (!ready) {
      if (service::stop_requested()) throw std::runtime_error("stopped by signal");
      if (Clock::now() > give_up)
        throw std::runtime_error("no READY heartbeat of the learner (trustfly-learner) within the peer timeout");
      heartbeats.wait(std::chrono::milliseconds(50));
      heartbeats.take_each([&](const trustfly_ServiceHeartbeat& h, const dds_sample_info_t&) {
        ready = ready || (std::string_view(h.service_name) == "learner" && h.vehicle_id == spec.vehicle_id &&
                          (h.state == trustfly_SERVICE_STATE_READY || h.state == trustfly_SERVICE_STATE_RUNNING));
      });
    }
    spdlog::info("the learner is listening: synchronous mode");
  }
  heartbeat.set_state(trustfly_SERVICE_STATE_READY, "waiting for the plant");

  // Real time: a state older than this is a missed deadline (the QoS deadline of the
  // state topic reports the same; whichever is seen first triggers the failsafe).
  const auto state_deadline = qos.deadline.value_or(std::chrono::nanoseconds(0));
  const std::uint64_t last_step = spec.step_count();
  std::uint64_t next_step = 0;
  std::uint32_t deadline_misses = 0;
  std::uint32_t states_rejected = 0;
  sim::ReceivedInputs state_checks(spec.vehicle_id, spec.control_period_s, last_step, spec.vehicle.rotor,
                                   !realtime);
  std::optional<trustfly_VehicleState> last_state;
  auto last_sample = Clock::now();
  const auto run_start = last_sample;
  bool was_fallback = false;

  // Snapshots and reports that have arrived: reports feed the link, snapshots are checked
  // and (if valid) adopted for the next update. Allocation-free on our side.
  // A learner restarted by its supervisor has new writers and counts versions from 1.
  dds_instance_handle_t report_writer = 0, snapshot_writer = 0;
  auto take_learner = [&] {
    if (adoption->poll()) {
      snapshots->adopt(adoption->learner());
      if (residuals) residuals->adopt(adoption->learner());
    }
    if (residuals) residuals->take_each([&](const trustfly_ResidualEstimate& r, const dds_sample_info_t& info) {
      if (info.publication_handle != report_writer) {
        if (report_writer != 0) {
          spdlog::info("step {}: reports from a new learner run", r.step);
          link.on_new_report_writer();
        }
        report_writer = info.publication_handle;
      }
      link.on_report(r.step, r.snapshot_version);
    });
    snapshots->take_each([&](const esn::SnapshotView& view, const bridge::SnapshotStats&) {
      if (snapshots->writer_of_last_snapshot() != snapshot_writer) {
        if (snapshot_writer != 0) {
          link.on_new_snapshot_writer();
          learning->begin_new_learner_run();
        }
        snapshot_writer = snapshots->writer_of_last_snapshot();
      }
      link.on_snapshot(view.version);
      const esn::SnapshotVerdict verdict = learning->offer_snapshot(view);
      if (!verdict.accepted()) spdlog::warn("snapshot v{} rejected: {}", view.version, esn::describe(verdict));
    }, [&](esn::SnapshotDecision refused) {
      learning->count_refused_snapshot(refused);
      spdlog::warn("snapshot of the learner refused before decoding: {}", esn::to_string(refused));
    });
  };
  // Synchronous mode: everything the learner published after consuming state k.
  auto wait_for_learner = [&](std::uint64_t k) {
    const auto give_up = Clock::now() + timeout;
    while (true) {
      take_learner();
      if (link.caught_up_with(k)) return;
      if (adoption->ever_adopted() && !adoption->learner_alive()) return;  // lost: fly on
      if (Clock::now() > give_up) {
        link.on_wait_timeout();
        return;
      }
      residuals->reader().wait(std::chrono::microseconds(500));
    }
  };
  // The step whose learner output was last waited for (each step waits at most once).
  std::optional<std::uint64_t> waited_for;
  // Main-loop paths: settles the learner's input of `step`, waiting in synchronous mode.
  auto prepare_learning = [&](std::uint64_t step) {
    learning->set_step(step);
    if (sync) {
      if (waited_for != step) {
        wait_for_learner(step);
      } else {
        take_learner();  // anything that came in while the state was taken
      }
      waited_for = step;
    } else {
      take_learner();
    }
  };
  auto report_fallback = [&] {
    const auto& ls = learning->learning_status();
    if (ls.fallback == was_fallback) return;
    was_fallback = ls.fallback;
    if (ls.fallback) {
      const char* why = ls.fallback_reason == sim::FallbackReason::kLearnerLost ? link.reason()
                                                                                 : sim::to_string(ls.fallback_reason);
      spdlog::warn("step {}: ESN compensation off, flying the base law ({})", ls.step, why);
      heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, std::string("fallback to the base law: ") + why);
    } else {
      spdlog::info("step {}: fresh valid snapshots again, ESN compensation back on (v{})", ls.step,
                   ls.applied_version);
      heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, common.mode);
    }
  };

  // Refusals are logged when their count reaches a power of two: every attack shows up
  // in the log without a flood of lines filling it.
  struct RateLimit {
    bool due(std::uint64_t count) const { return (count & (count - 1)) == 0; }
  } rejections;

  // The controller's own loop latency: state taken -> its command written, in a fixed
  // histogram (no allocation per step); its running p50/p99/max go into every status.
  sim::LatencyHistogram loop_latency;
  // Listener path: writes that would block wait for the main thread, in order.
  dds::OrderedWrites out;
  auto emit = [&](auto& writer, const auto& sample) {
    if (in_listener) {
      out.write(writer, sample);
    } else {
      writer.write(sample);
    }
  };
  auto now_s = [&] { return std::chrono::duration<double>(Clock::now() - run_start).count(); };
  // Computes and writes the command for state `m` and the status; `received` (when the
  // state was taken) is empty for a failsafe repeat, which has no state of its own.
  auto failsafe_mode = [](control::FailsafePhase phase) {
    return phase == control::FailsafePhase::kLevel ? trustfly_CONTROL_MODE_FAILSAFE_LEVEL
                                                   : trustfly_CONTROL_MODE_FAILSAFE_DESCENT;
  };
  bool reference_failsafe = false;
  // `m` is a state whose fields are all finite (answer_state checks).
  auto publish = [&](const trustfly_VehicleState& m, double sim_time_s, std::optional<Clock::time_point> received) {
    const double t_wall = now_s();
    const dynamics::RigidBodyState measured = bridge::rigid_body_state(m);
    const trajectory::ReferencePoint* ref = external.reference(sim_time_s, measured);
    if (external.failsafe_active() != reference_failsafe) {
      reference_failsafe = external.failsafe_active();
      if (reference_failsafe) {
        spdlog::warn("step {}: only refused setpoints for {} s: failsafe (level, hover thrust, then descent)", m.step,
                     spec.reference_envelope.reject_failsafe_s);
        heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, "failsafe: external setpoints refused");
      } else {
        spdlog::info("step {}: valid setpoints again: failsafe ended", m.step);
        heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, common.mode);
      }
    }
    trajectory::ReferencePoint failsafe_ref;
    if (failsafe.active()) {
      failsafe_ref = failsafe.reference(t_wall);
      ref = &failsafe_ref;
    }
    const Eigen::Vector3d measured_acceleration_ned_mps2(m.acceleration_ned_mps2[0], m.acceleration_ned_mps2[1],
                                                        m.acceleration_ned_mps2[2]);
    bridge::ActuatorCommand command =
        control.compute(sim_time_s, measured, ref, &measured_acceleration_ned_mps2);
    if (failsafe.active()) {
      command.mode = failsafe_mode(failsafe.phase(t_wall));
    } else if (external.failsafe_active()) {
      command.mode = failsafe_mode(external.failsafe_phase(sim_time_s));
    }
    const bridge::Stamp stamp{m.vehicle_id, m.step, sim_time_s, core::wall_time_ns()};
    emit(command_writer, bridge::to_message(stamp, command));
    if (received) loop_latency.add(std::chrono::duration<double>(Clock::now() - *received).count());
    auto status = service::controller_status_message(stamp, control, command, external.active());
    service::fill_setpoint_status(status, external.counters(), external.failsafe_active());
    status.commands_replaced = static_cast<std::uint32_t>(control.commands_replaced());
    status.states_rejected = states_rejected;
    status.deadline_misses = deadline_misses;
    const sim::LatencySummary latency = loop_latency.summary();  // stops at the p99 bin: cheap
    status.loop_latency_p50_s = latency.p50_s;
    status.loop_latency_p99_s = latency.p99_s;
    status.loop_latency_max_s = latency.max_s;
    controller::add_refusals(status, snapshots ? &*snapshots : nullptr, adoption ? &*adoption : nullptr,
                             residuals ? &*residuals : nullptr);
    emit(status_writer, status);
  };
  // Checked as it is taken, before a synchronous controller waits for the learner's
  // answer to its step: the plant's states are finite, plausible and in order
  // (sim::ReceivedInputs), so a refused one was forged; it is never answered and never
  // reaches the law, and the genuine state of the step is answered as usual.
  auto refuse_state = [&](const trustfly_VehicleState& m) {
    const auto reason = state_checks.accept(m);
    if (reason == sim::InputReject::kNone) return false;
    ++states_rejected;
    if (rejections.due(states_rejected))
      spdlog::warn("step {}: measured state refused ({}; {} so far)", m.step, sim::to_string(reason), states_rejected);
    return true;
  };
  // The answer to one measured state once its learner input is settled (both paths).
  auto answer_state = [&](const trustfly_VehicleState& m, Clock::time_point received) {
    last_state = m;
    if (external_learner) {
      learning->set_learner_alive(link.alive(m.step, adoption->learner_alive(), adoption->ever_adopted()));
    }
    publish(m, m.sim_time_s, received);
    if (learning) report_fallback();
    heartbeat.set_progress(m.step, m.sim_time_s);
    if (next_step == 0) heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, common.mode);
    next_step = m.step + 1;
  };
  auto take_reference = [&] {
    reference_reader.take_each([&](const trustfly_ReferenceSetpoint& r, const dds_sample_info_t&) {
      const bool was_active = external.active();
      const std::uint64_t step = last_state ? last_state->step : 0;
      const double time_s = last_state ? last_state->sim_time_s : 0.0;
      const control::SetpointVerdict verdict = external.offer(r, step, time_s, control.reference());
      const auto& counts = external.counters();
      if (!verdict.accepted() && rejections.due(counts.rejected)) {
        spdlog::warn("step {}: setpoint refused: {} ({} refused, {} accepted so far)", step, counts.last_reason.data(),
                     counts.rejected, counts.accepted);
      }
      if (!was_active && external.active()) {
        spdlog::info(verdict.accepted() ? "external reference received: it takes over from the scenario trajectory"
                                        : "external reference refused before any valid one: holding position");
      }
    });
  };

  // Lockstep: answer each state on Cyclone's receive thread, in data-available listeners,
  // instead of waking this thread for it: one thread wake-up less per step on the
  // critical path (bench_dds_roundtrip: a round trip costs 29 us in listener mode, 50 us
  // with a waitset). A synchronous controller listens to the learner's reports and
  // snapshots too and answers state k once the learner's answer to it is in. This thread
  // watches for the end, a signal, the peer timeouts and a learner that stays silent,
  // and sends the writes that would have blocked the receive thread (dds::OrderedWrites:
  // the acknowledgements that release them arrive on that very thread). The listeners
  // only try the mutex: its holder may be this thread waiting for those acknowledgements.
  // --answer-in-listener=false: the waitset loop below.
  if (in_listener) {
    std::optional<trustfly_VehicleState> held;  // taken, waiting for the learner (sync)
    Clock::time_point held_at;
    service::ListenerSteps::Loop loop;
    loop.step = [&](bool on_main) {
      take_reference();
      while (next_step <= last_step) {
        if (!held) {
          if (state_reader.take_each(
                  [&](const trustfly_VehicleState& m, const dds_sample_info_t&) {
                    if (!refuse_state(m)) held = m;
                  },
                  1) == 0)
            break;
          if (!held) continue;
          held_at = last_sample = Clock::now();
        }
        if (external_learner) {
          learning->set_step(held->step);
          take_learner();
          if (sync && !link.caught_up_with(held->step)) {
            const bool lost = adoption->ever_adopted() && !adoption->learner_alive();  // fly on
            if (!lost) {
              if (!on_main || Clock::now() - held_at <= timeout) break;  // its answer is not in yet
              link.on_wait_timeout();
            }
          }
        }
        answer_state(*held, held_at);
        held.reset();
        if (out.pending()) break;  // the rest after this thread has sent it
      }
    };
    loop.done = [&] { return next_step > last_step; };
    loop.keep_going = [&] {
      if (service::stop_requested()) throw std::runtime_error("stopped by signal");
      if (!held && Clock::now() - last_sample > timeout)
        throw std::runtime_error("no sample on topic 'trustfly/state/measured' (the plant) for " +
                                 std::to_string(spec.peer_timeout_s + 5.0) + " s");
      return true;
    };
    service::ListenerSteps schedule(out, timeout, std::move(loop));
    auto listen = [&](auto& reader, bool on) {
      if (on) {
        reader.on_data_available([&] { schedule.on_data(); });
      } else {
        reader.on_data_available({});  // waits for a running callback
      }
    };
    auto attach = [&](bool on) {
      listen(state_reader, on);
      if (sync) {
        listen(residuals->reader(), on);
        listen(snapshots->reader(), on);
      }
    };
    schedule.run([&] { attach(true); }, [&] { attach(false); });
  }

  while (next_step <= last_step) {
    if (service::stop_requested()) throw std::runtime_error("stopped by signal");
    const auto wait_for = realtime ? std::chrono::duration_cast<std::chrono::nanoseconds>(
                                         std::chrono::duration<double>(spec.control_period_s))
                                   : std::chrono::nanoseconds(std::chrono::milliseconds(100));
    // Synchronous mode: the plant's state k reaches us before the learner's answer to it
    // (the learner needs that state), so after step 0 wait for the learner first and take
    // the state when it is done: one wake-up per step instead of two (state, then report).
    // Lockstep states come in order, so the next one is state next_step.
    if (sync && next_step > 0 && waited_for != next_step) {
      learning->set_step(next_step);
      wait_for_learner(next_step);
      waited_for = next_step;
    }
    const bool got = state_reader.wait(wait_for);
    if (realtime && last_state) {
      const auto missed = state_reader.deadline_missed_status();
      const bool late = Clock::now() - last_sample > state_deadline;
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
        publish(*last_state, last_state->sim_time_s, std::nullopt);
        continue;
      }
    }
    if (!got) {
      if (Clock::now() - last_sample > timeout)
        throw std::runtime_error("no sample on topic 'trustfly/state/measured' (the plant) for " +
                                 std::to_string(spec.peer_timeout_s + 5.0) + " s");
      continue;
    }
    last_sample = Clock::now();
    take_reference();
    state_reader.take_each([&](const trustfly_VehicleState& m, const dds_sample_info_t&) {
      if (refuse_state(m)) return;
      const auto received = Clock::now();
      if (realtime) {
        const bool was_active = failsafe.active();
        failsafe.input_on_time(now_s());
        if (was_active && !failsafe.active()) {
          spdlog::info("measured state back on time: failsafe ended");
          heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, "realtime");
        }
      }
      if (external_learner) prepare_learning(m.step);
      answer_state(m, received);
    });
  }
  dds_wait_for_acks(command_writer.handle(), DDS_SECS(2));
  dds_wait_for_acks(status_writer.handle(), DDS_SECS(2));
  heartbeat.set_state(trustfly_SERVICE_STATE_FINISHED, "scenario ended");
  const sim::LatencySummary latency = loop_latency.summary();
  spdlog::info("loop latency state -> command p50 {:.1f} us, p99 {:.1f} us, max {:.1f} us ({} states); {} writes "
               "waited for the main thread",
               latency.p50_s * 1e6, latency.p99_s * 1e6, latency.max_s * 1e6, latency.count, out.deferred());
  if (learning) {
    const auto& ls = learning->learning_status();
    spdlog::info("answered {} states; {} deadline misses; snapshots: {} applied, {} rejected, {} fallbacks; "
                 "scenario ended",
                 next_step, deadline_misses, ls.snapshots_applied, ls.snapshots_rejected, ls.fallbacks);
    controller::log_refusals(ls, snapshots ? &*snapshots : nullptr, adoption ? &*adoption : nullptr,
                             residuals ? &*residuals : nullptr);
  } else {
    spdlog::info("answered {} states; {} deadline misses; scenario ended", next_step, deadline_misses);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-controller: flight controller service", "trustfly-controller"};
  tf::service::CommonOptions common;
  tf::service::add_common_options(app, common, "controller");
  std::string controller;
  LearnerOptions learner;
  app.add_option("--controller", controller,
                 "none, nominal, adaptive, logmap, esn or adaptive+esn (default: the scenario's)");
  app.add_option("--learner", learner.mode,
                 "esn controllers: async (newest snapshot of trustfly-learner), sync (lockstep: wait for the "
                 "snapshot trained through k-1; identical to the embedded run) or embedded (train in process)")
      ->check(CLI::IsMember({"async", "sync", "embedded"}));
  app.add_option("--answer-in-listener", learner.answer_in_listener,
                 "lockstep: compute and publish each command on Cyclone's receive thread (one wake-up less per "
                 "step); false: on the main thread (default: true with a learner process, else false)");
  app.add_option("--learner-silence-steps", learner.silence_steps,
                 "real time: the learner is lost when its reports lag the control step by more than this")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1000}));
  CLI11_PARSE(app, argc, argv);
  tf::core::init_logging("controller", common.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("controller", [&] { return run(common, controller, learner); });
}
