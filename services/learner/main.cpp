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
// learned from (bridge::ReceivedInputs: vehicle, finite, plausible, step and time); refused
// ones are counted per reason, logged at powers of two and reported in the heartbeat's
// detail and the last log line. Ends after the scenario's last state, or on SIGTERM.
#include <chrono>

#include <spdlog/spdlog.h>

#include "endpoints.hpp"
#include "input_checks.hpp"
#include "pairing.hpp"
#include "tf/bridge/messages.hpp"
#include "tf/bridge/snapshot.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/esn/learner.hpp"
#include "tf/service/node.hpp"
#include "tf/sim/roles.hpp"

namespace {

using namespace tf;
using Clock = std::chrono::steady_clock;

esn::StateSample sample_of(const trustfly_VehicleState& m) {
  const Eigen::Vector3d measured_acceleration_ned_mps2(m.acceleration_ned_mps2[0], m.acceleration_ned_mps2[1],
                                                      m.acceleration_ned_mps2[2]);
  return sim::esn_state_sample(m.step, bridge::rigid_body_state(m), measured_acceleration_ned_mps2);
}

int run(const service::CommonOptions& common, std::uint64_t snapshot_interval, bool answer_in_listener) {
  service::Node node(common, "learner", answer_in_listener);
  const sim::ScenarioSpec& spec = node.spec();
  const bool realtime = node.realtime();
  const sim::LearningControllerParams params = sim::learning_params_for_run(
      spec.controllers, sim::ControllerContext{node.seed(), spec.control_period_s, true});
  esn::Learner learner(esn::LearnerConfig{params.reservoir, params.readout, params.model});
  const dynamics::Mixer mixer(spec.vehicle);
  learner::LearnerEndpoints io(node);
  spdlog::info("scenario '{}', seed {}, reservoir {} x {} ({} features, fingerprint {:016x}), window {}, {} mode, "
               "DDS domain {}",
               spec.name, node.seed(), params.reservoir.layer_count, params.reservoir.units_per_layer,
               learner.feature_count(), learner.fingerprint(), params.readout.window_samples, common.mode,
               common.domain_id);
  io.wait_for_peers(node.peer_timeout());
  node.ready("listening to the plant and the controller");

  const std::uint64_t last_step = spec.step_count();
  // Real time: a state whose command is not in after one period is trained with the
  // newest older command (the plant held it too). Lockstep: wait for it.
  const auto command_patience = realtime ? std::chrono::duration_cast<std::chrono::nanoseconds>(
                                               std::chrono::duration<double>(spec.control_period_s))
                                         : node.peer_timeout();
  learner::StatePairing pairing;
  learner::InputChecks checks(node);
  std::uint64_t processed = 0, trained = 0, inexact = 0, published = 0;
  std::uint64_t published_version = 0;  // newest readout version on the wire
  double last_step_time_s = 0.0;         // duration of the step that trained it
  bool running = false, finished = false;
  auto last_input = Clock::now(), front_since = last_input;
  std::uint64_t front_step = ~std::uint64_t{0};

  // States first: a command is checked against the newest state (bridge::ReceivedInputs).
  auto drain = [&] {
    const std::size_t states = io.states.take_each([&](const trustfly_VehicleState& m, const dds_sample_info_t&) {
      if (checks.accept(m, "state", running)) pairing.add_state(sample_of(m), m.sim_time_s);
    });
    io.commands.take_each([&](const trustfly_ActuatorCommand& m, const dds_sample_info_t&) {
      if (!checks.accept(m, "command", running)) return;
      const dynamics::ThrustTorque w = sim::applied_wrench(mixer, bridge::actuator_command(m).rotor_speed_cmd_radps);
      pairing.add_command(m.step, esn::AppliedWrench{w.thrust_N, w.torque_body_Nm});
    });
    if (states > 0) last_input = Clock::now();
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
    drain();
    const bool due = learner.version() >= published_version + snapshot_interval ||
                     (learner.version() > published_version && pair.state.step >= last_step);
    if (due && !pairing.has_state()) {
      const esn::SnapshotView snapshot = learner.snapshot_view();
      const auto& report = learner.last_train_report();
      const bridge::SnapshotStats stats{static_cast<std::uint32_t>(report.samples), report.residual_rms,
                                        report.condition_number, last_step_time_s};
      // The snapshot before the residual report that announces it (see the file comment).
      node.write(io.weights, bridge::to_message(stamp, snapshot, stats));
      published_version = learner.version();
      ++published;
    }
    bridge::ResidualReport report;
    report.prediction = r.prediction;
    report.label_valid = r.label.valid;
    report.label = r.label.label;
    report.snapshot_version = published_version;
    node.write(io.residuals, bridge::to_message(stamp, report));
    ++processed;
    node.progress(pair.state.step, pair.sim_time_s);
    if (!running) {
      spdlog::info("first state: step {}", pair.state.step);
      running = true;
      node.running(common.mode + checks.tail());
    }
    return pair.state.step >= last_step;
  };

  service::Node::Steps role;
  role.step = [&](bool) {
    while (!finished && !node.writes_pending()) {
      drain();
      if (!pairing.has_state()) break;
      if (pairing.front_step() != front_step) {
        front_step = pairing.front_step();
        front_since = Clock::now();
      }
      // Real time: a state whose command is late is learned with the newest older one.
      const bool give_up = realtime && Clock::now() - front_since > command_patience;
      const auto pair = pairing.next(give_up);
      if (!pair) break;  // its command is not in yet
      finished = learn(*pair);
    }
  };
  role.done = [&] { return finished; };
  role.watch = [&](bool) {
    const auto now = Clock::now();
    if (!pairing.has_state() && now - last_input > node.silence_timeout())
      throw std::runtime_error("no sample on topic '" + std::string(io.states.spec().name) + "' for " +
                               std::to_string(spec.peer_timeout_s + 5.0) + " s, after " + std::to_string(processed) +
                               " states");
    if (!realtime && pairing.has_state() && pairing.front_step() == front_step && now - front_since > command_patience)
      throw std::runtime_error("no command of step " + std::to_string(front_step - 1) +
                               " on topic 'trustfly/actuator/command' (the controller) within the peer timeout");
    return true;
  };
  // In synchronous mode the learner is on the critical path (plant -> learner ->
  // controller -> plant): a wake-up lost to a race costs at most 20 ms.
  role.wake_interval = std::chrono::milliseconds(20);
  role.stop_quietly = true;
  node.wake_on(io.states);
  node.wake_on(io.commands);
  node.run_steps(std::move(role));
  if (node.stopped()) spdlog::info("stopped by signal after {} states", processed);

  node.drain(io.weights, io.residuals);
  node.finished(node.stopped() ? "stopped" : "scenario ended", checks.tail());
  spdlog::info("learned from {} states ({} without their own command), {} retrains, {} snapshots published "
               "(the others superseded before they were sent), last version {}; {} writes waited for the main thread; "
               "{}",
               processed, inexact, trained, published, learner.version(), node.writes_deferred(), checks.summary());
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
