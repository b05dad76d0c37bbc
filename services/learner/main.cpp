// trustfly-learner: Algorithm 2 (thesis Ch. 5) off the control path. Per measured state
// k it labels step k-1 (5.5) with the wrench the controller applied over [k-1, k] (the
// mixer's thrust and torques of the commanded rotor speeds, sim::applied_wrench, exactly
// what the in-process learner is given), slides the window, retrains the readout (5.3)
// and publishes
//   trustfly/learner/esn_weights  the snapshot, after every retrain (trained through k-1)
//                                 unless the next state is already waiting (see below)
//   trustfly/learner/residual     its prediction y[k] and the label of k-1, every state;
//                                 snapshot_version names the newest published readout,
//                                 so a synchronous controller knows what to wait for
// A learner that is behind (asynchronous controller, or catching up on the late-joiner
// history) does not publish a readout that the next state's retrain supersedes at once:
// an asynchronous controller only ever adopts the newest one, and each snapshot costs a
// 5 kB sample on the wire and a check on the controller's core. When it has caught up,
// the newest readout goes out. A synchronous controller never lets the plant run ahead
// of the learner (state k+1 needs command k, which waits for this snapshot), so there
// every readout is published, in order, as before.
// The reservoir is the controller's (same configuration, seed learner_seed(run seed)),
// so the fingerprints agree. Every received state and command is checked before it is
// learned from (sim::ReceivedInputs: vehicle, finite, plausible, step and time); refused
// ones are counted per reason, logged at powers of two and reported in the heartbeat's
// detail and the last log line. Ends after the scenario's last state, or on SIGTERM.
#include <spdlog/spdlog.h>

#include <array>
#include <chrono>

#include "pairing.hpp"
#include "tf/bridge/messages.hpp"
#include "tf/bridge/snapshot.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/dds/ordered_writes.hpp"
#include "tf/esn/learner.hpp"
#include "tf/service/listener_steps.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/sim/received_inputs.hpp"
#include "tf/sim/roles.hpp"

namespace {

using namespace tf;
using Clock = std::chrono::steady_clock;
using std::chrono::nanoseconds;

nanoseconds seconds_ns(double s) { return std::chrono::duration_cast<nanoseconds>(std::chrono::duration<double>(s)); }

esn::StateSample sample_of(const trustfly_VehicleState& m) {
  const Eigen::Vector3d measured_acceleration_ned_mps2(m.acceleration_ned_mps2[0], m.acceleration_ned_mps2[1],
                                                      m.acceleration_ned_mps2[2]);
  return sim::esn_state_sample(m.step, bridge::rigid_body_state(m), measured_acceleration_ned_mps2);
}

struct LearnerEndpoints {
  LearnerEndpoints(const dds::Participant& p, const dds::QosOverrides& stream, const dds::QosOverrides& weights_qos,
                   const dds::QosOverrides& residual_qos)
      : states(p, dds::topic_spec("state_measured"), stream),
        commands(p, dds::topic_spec("actuator_command"), stream),
        weights(p, dds::topic_spec("esn_weights"), weights_qos),
        residuals(p, dds::topic_spec("residual_estimate"), residual_qos) {}

  // READY once we hear the plant. Nothing is lost if its writer learns of our reader a
  // moment later: the lockstep streams serve their first steps to late joiners
  // (service::lockstep_qos), and a real-time learner starts with whatever comes.
  void wait_for_peers(nanoseconds timeout) {
    if (!states.wait_for_writers(1, timeout))
      throw std::runtime_error("no writer of 'trustfly/state/measured' (the plant) appeared within the peer timeout");
    // An asynchronous lockstep controller reads the snapshots only, not the reports.
    if (!weights.wait_for_readers(1, timeout)) spdlog::warn("nobody reads the snapshots yet; training anyway");
  }

  dds::Reader<trustfly_VehicleState> states;
  dds::Reader<trustfly_ActuatorCommand> commands;
  dds::Writer<trustfly_EsnWeightSnapshot> weights;
  dds::Writer<trustfly_ResidualEstimate> residuals;
};

int run(const service::CommonOptions& common, std::uint64_t snapshot_interval, bool answer_in_listener) {
  const sim::ScenarioSpec spec = service::load_scenario_for(common);
  const std::uint64_t seed = service::run_seed(common, spec);
  const bool realtime = common.mode == "realtime";
  const sim::LearningControllerParams params = sim::learning_params_for_run(
      spec.controllers, sim::ControllerContext{seed, spec.control_period_s, true});
  esn::Learner learner(esn::LearnerConfig{params.reservoir, params.readout, params.model});
  const dynamics::Mixer mixer(spec.vehicle);

  dds::Participant participant(service::participant_options(common));
  service::Heartbeat heartbeat(participant, "learner", spec.vehicle_id);
  // Lockstep: keep every sample, no deadlines. Real time: the table (newest snapshot, 1 s
  // deadline; a residual stream without deadline), never blocking on a slow reader.
  const dds::QosOverrides stream = service::stream_qos(common, spec);
  dds::QosOverrides weights_qos, residual_qos = service::lockstep_qos();
  if (realtime) {
    weights_qos.max_blocking = residual_qos.max_blocking = std::chrono::milliseconds(1);
    residual_qos.deadline.reset();
    residual_qos.history_depth.reset();
  } else {
    weights_qos.deadline = nanoseconds(0);
  }
  // Lockstep: learn in data-available listeners, on Cyclone's receive thread (below),
  // whose writes must never block (dds::OrderedWrites).
  const bool in_listener = !realtime && answer_in_listener;
  if (in_listener) weights_qos.max_blocking = residual_qos.max_blocking = dds::kNeverBlock;
  LearnerEndpoints io(participant, stream, weights_qos, residual_qos);
  spdlog::info("scenario '{}', seed {}, reservoir {} x {} ({} features, fingerprint {:016x}), window {}, {} mode, "
               "DDS domain {}",
               spec.name, seed, params.reservoir.layer_count, params.reservoir.units_per_layer,
               learner.feature_count(), learner.fingerprint(), params.readout.window_samples, common.mode,
               common.domain_id);
  const auto peer_timeout = seconds_ns(spec.peer_timeout_s);
  io.wait_for_peers(peer_timeout);
  heartbeat.set_state(trustfly_SERVICE_STATE_READY, "listening to the plant and the controller");

  const std::uint64_t last_step = spec.step_count();
  // Real time: a state whose command is not in after one period is trained with the
  // newest older command (the plant held it too). Lockstep: wait for it.
  const auto command_patience = realtime ? seconds_ns(spec.control_period_s) : peer_timeout;
  const auto silence_limit = seconds_ns(spec.peer_timeout_s + 5.0);
  learner::StatePairing pairing;
  std::uint64_t processed = 0, trained = 0, inexact = 0, published = 0;
  std::uint64_t published_version = 0;  // newest readout version on the wire
  double last_step_time_s = 0.0;         // duration of the step that trained it
  bool running = false;
  auto last_input = Clock::now();
  auto front_since = Clock::now();
  std::uint64_t front_step = ~std::uint64_t{0};
  dds::OrderedWrites out;  // listener path: writes that would block wait for the main thread
  auto emit = [&](auto& writer, const auto& sample) {
    if (in_listener) {
      out.write(writer, sample);
    } else {
      writer.write(sample);
    }
  };

  sim::ReceivedInputs inputs(spec.vehicle_id, spec.control_period_s, last_step, spec.vehicle.rotor, !realtime);
  std::array<char, 512> refusals{};  // the heartbeat carries its first 127 characters
  auto refused = [&](sim::InputReject reason, const char* what, std::uint64_t step) {
    const std::uint64_t n = inputs.refused();
    if ((n & (n - 1)) != 0) return;  // every attack is visible, none floods the log
    inputs.describe(refusals);
    spdlog::warn("{} of step {} refused ({}), not learned from; {}", what, step, sim::to_string(reason),
                 refusals.data());
    heartbeat.set_state(running ? trustfly_SERVICE_STATE_RUNNING : trustfly_SERVICE_STATE_READY,
                        common.mode + "; " + refusals.data());
  };
  // States first: a command is checked against the newest state (ReceivedInputs).
  auto drain = [&] {
    const std::size_t states = io.states.take_each([&](const trustfly_VehicleState& m, const dds_sample_info_t&) {
      if (const auto r = inputs.accept(m); r != sim::InputReject::kNone) return refused(r, "state", m.step);
      pairing.add_state(sample_of(m), m.sim_time_s);
    });
    io.commands.take_each([&](const trustfly_ActuatorCommand& m, const dds_sample_info_t&) {
      if (const auto r = inputs.accept(m); r != sim::InputReject::kNone) return refused(r, "command", m.step);
      const dynamics::ThrustTorque w = sim::applied_wrench(mixer, bridge::actuator_command(m).rotor_speed_cmd_radps);
      pairing.add_command(m.step, esn::AppliedWrench{w.thrust_N, w.torque_body_Nm});
    });
    return states;
  };

  // Learns from one state and its command, publishes; true after the scenario's last state.
  auto learn = [&](const learner::StatePairing::Pair& pair) {
    if (!pair.exact && pair.state.step > 0) ++inexact;

    const auto t0 = Clock::now();
    const esn::LearnerStepResult& r = learner.step(pair.state, pair.applied);
    const double step_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    const bridge::Stamp stamp{spec.vehicle_id, pair.state.step, pair.sim_time_s, core::wall_time_ns()};
    if (r.trained) ++trained;
    if (r.trained) last_step_time_s = step_time_s;
    // Publish the newest readout unless the next state is already in (it retrains at once).
    if (drain() > 0) last_input = Clock::now();
    const bool due = learner.version() >= published_version + snapshot_interval ||
                     (learner.version() > published_version && pair.state.step >= last_step);
    if (due && !pairing.has_state()) {
      const esn::SnapshotView snapshot = learner.snapshot_view();
      const auto& report = learner.last_train_report();
      const bridge::SnapshotStats stats{static_cast<std::uint32_t>(report.samples), report.residual_rms,
                                        report.condition_number, last_step_time_s};
      // The snapshot before the residual report that announces it (see the file comment).
      emit(io.weights, bridge::to_message(stamp, snapshot, stats));
      published_version = learner.version();
      ++published;
    }
    bridge::ResidualReport report;
    report.prediction = r.prediction;
    report.label_valid = r.label.valid;
    report.label = r.label.label;
    report.snapshot_version = published_version;
    emit(io.residuals, bridge::to_message(stamp, report));
    ++processed;
    heartbeat.set_progress(pair.state.step, pair.sim_time_s);
    if (!running) {
      spdlog::info("first state: step {}", pair.state.step);
      running = true;
      heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING,
                          inputs.refused() ? common.mode + "; " + refusals.data() : common.mode);
    }
    return pair.state.step >= last_step;
  };

  // Lockstep: learn on Cyclone's receive thread, in data-available listeners of the states
  // and the commands, instead of waking this thread for each (in synchronous mode the
  // learner is on the critical path: plant -> learner -> controller -> plant). This thread
  // watches for the end, a signal and the peer timeouts, and sends the writes that would
  // have blocked the receive thread (the acknowledgements that release them arrive on
  // that very thread: dds::OrderedWrites). The listeners only try the mutex: its holder
  // may be this thread waiting for those acknowledgements.
  bool finished = false;
  if (in_listener) {
    service::ListenerSteps::Loop loop;
    loop.step = [&](bool) {
      while (!finished && !out.pending()) {
        if (drain() > 0) last_input = Clock::now();
        if (!pairing.has_state()) break;
        if (pairing.front_step() != front_step) {
          front_step = pairing.front_step();
          front_since = Clock::now();
        }
        const auto pair = pairing.next(false);
        if (!pair) break;  // its command is not in yet
        finished = learn(*pair);
      }
    };
    loop.done = [&] { return finished; };
    loop.keep_going = [&] {
      const auto now = Clock::now();
      if (service::stop_requested()) {
        spdlog::info("stopped by signal after {} states", processed);
        return false;
      }
      if (!pairing.has_state() && now - last_input > silence_limit)
        throw std::runtime_error("no sample on topic 'trustfly/state/measured' (the plant) for " +
                                 std::to_string(spec.peer_timeout_s + 5.0) + " s, after " + std::to_string(processed) +
                                 " states");
      if (pairing.has_state() && pairing.front_step() == front_step && now - front_since > command_patience)
        throw std::runtime_error("no command of step " + std::to_string(front_step - 1) +
                                 " on topic 'trustfly/actuator/command' (the controller) within the peer timeout");
      return true;
    };
    // The learner is on the synchronous critical path: a wake-up lost to the race costs
    // at most 20 ms.
    loop.wake_interval = std::chrono::milliseconds(20);
    service::ListenerSteps schedule(out, peer_timeout, std::move(loop));
    schedule.run(
        [&] {
          io.states.on_data_available([&] { schedule.on_data(); });
          io.commands.on_data_available([&] { schedule.on_data(); });
        },
        [&] {
          io.states.on_data_available({});  // waits for a running callback
          io.commands.on_data_available({});
        });
    finished = true;
  }

  while (!finished) {
    if (service::stop_requested()) {
      spdlog::info("stopped by signal after {} states", processed);
      break;
    }
    if (drain() > 0) last_input = Clock::now();
    if (!pairing.has_state()) {
      if (Clock::now() - last_input > silence_limit)
        throw std::runtime_error("no sample on topic 'trustfly/state/measured' (the plant) for " +
                                 std::to_string(spec.peer_timeout_s + 5.0) + " s, after " +
                                 std::to_string(processed) + " states");
      io.states.wait(std::chrono::milliseconds(20));
      continue;
    }
    if (pairing.front_step() != front_step) {
      front_step = pairing.front_step();
      front_since = Clock::now();
    }
    const bool give_up = Clock::now() - front_since > command_patience;
    if (give_up && !realtime)
      throw std::runtime_error("no command of step " + std::to_string(front_step - 1) +
                               " on topic 'trustfly/actuator/command' (the controller) within the peer timeout");
    const auto pair = pairing.next(give_up);
    if (!pair) {
      io.commands.wait(std::chrono::microseconds(200));
      continue;
    }
    if (learn(*pair)) break;
  }
  dds_wait_for_acks(io.weights.handle(), DDS_SECS(2));
  dds_wait_for_acks(io.residuals.handle(), DDS_SECS(2));
  inputs.describe(refusals);
  const std::string ended = service::stop_requested() ? "stopped" : "scenario ended";
  heartbeat.set_state(trustfly_SERVICE_STATE_FINISHED, inputs.refused() ? ended + "; " + refusals.data() : ended);
  spdlog::info("learned from {} states ({} without their own command), {} retrains, {} snapshots published "
               "(the others superseded before they were sent), last version {}; {} writes waited for the main thread; "
               "{}",
               processed, inexact, trained, published, learner.version(), out.deferred(),
               inputs.refused() ? refusals.data() : "no state or command refused");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-learner: online ESN residual learner (thesis Ch. 5)", "trustfly-learner"};
  tf::service::CommonOptions common;
  tf::service::add_common_options(app, common, "learner");
  std::uint64_t snapshot_interval = 1;
  app.add_option("--snapshot-interval", snapshot_interval,
                 "publish a readout only when it is this many retrains newer than the last one published "
                 "(1: every retrain; a synchronous controller needs 1, an asynchronous one adopts the newest)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1000}))
      ->capture_default_str();
  bool answer_in_listener = true;
  app.add_option("--answer-in-listener", answer_in_listener,
                 "lockstep: learn and publish on Cyclone's receive thread (one wake-up less per state); "
                 "false: on the main thread")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  tf::core::init_logging("learner", common.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("learner", [&] { return run(common, snapshot_interval, answer_in_listener); });
}
