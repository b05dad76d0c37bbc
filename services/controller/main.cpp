// trustfly-controller: answers each measured state with the actuator command of the same
// step (lockstep), and publishes its status. An external reference on
// trustfly/reference/setpoint, once present, takes over from the scenario trajectory
// (control_step.hpp: what one answer computes and what is refused).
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
//          the learner's READY heartbeat before its first command, so that a missing
//          learner is an error and not a silent fallback.
// When the learner is lost (liveliness of its snapshots, silence in real time, a vain
// synchronous wait) or its weights go stale, the base law flies alone; the status says so
// (snapshot_version_applied 0) and so do the heartbeat and the log.
#include <optional>

#include <spdlog/spdlog.h>

#include "control_step.hpp"
#include "fallback_log.hpp"
#include "learner_session.hpp"
#include "wire_limits.hpp"
#include "tf/core/logging.hpp"
#include "tf/service/node.hpp"
#include "tf/service/peer_waits.hpp"
#include "tf/sim/estimator_role.hpp"

namespace {

using namespace tf;
using Clock = std::chrono::steady_clock;

struct LearnerOptions {
  std::string mode = "async";       ///< async | sync | embedded
  std::uint64_t silence_steps = 1;  ///< real time: reports may lag this many steps
  /// Lockstep: answer on the receive thread; unset: with a learner process.
  std::optional<bool> answer_in_listener;
};

int run(const service::CommonOptions& common, const std::string& controller_name, const LearnerOptions& lopt) {
  const bool realtime = common.mode == "realtime";
  std::string name = controller_name;
  bool external_learner = false, sync = false;
  // Answering in a listener pays with a learner process on the controller's core; a
  // controller alone on its core is faster on its main thread (docs/topics.md, "Lockstep
  // throughput").
  service::Node node(common, "controller", false, [&](const sim::ScenarioSpec& spec, std::uint64_t seed) {
    if (name.empty()) name = spec.controllers.default_controller;
    external_learner = (name == "esn" || name == "adaptive+esn") && lopt.mode != "embedded";
    sync = external_learner && lopt.mode == "sync";
    return controller::participant_options(common, spec, name, seed);
  });
  if (sync && realtime) throw std::invalid_argument("--learner sync needs --mode lockstep (real time cannot wait)");
  node.set_in_listener(lopt.answer_in_listener.value_or(external_learner));
  const sim::ScenarioSpec& spec = node.spec();

  sim::ControllerRole control(spec, name, node.seed(),
                              external_learner ? sim::LearnerPlacement::kExternal : sim::LearnerPlacement::kInProcess);
  sim::LearningController* learning = control.learning();
  std::optional<controller::LearnerSession> learner;
  if (external_learner) learner.emplace(node, *learning, sync, lopt.silence_steps);
  dds::Reader<trustfly_VehicleState> state_reader(
      node.participant(), dds::topic_spec(sim::flown_state_topic_id(spec.state_source)),
      node.stream_qos());
  controller::ControlStep step(node, control, learner ? &*learner : nullptr);
  spdlog::info("scenario '{}', controller {}{}, {} mode, DDS domain {}", spec.name, name,
               learning ? " (learner: " + lopt.mode + ")" : std::string(), common.mode, common.domain_id);
  const auto timeout = node.silence_timeout();
  if (sync) {
    node.ready("waiting for the learner");
    service::wait_for_ready(node.participant(), "learner", spec.vehicle_id, timeout);
    spdlog::info("the learner is listening: synchronous mode");
  }
  node.ready("waiting for the plant");

  const std::uint64_t last_step = spec.step_count();
  std::uint64_t next_step = 0;
  bool was_fallback = false;
  controller::FallbackLog fallback_log(spec.control_period_s, 1.0);
  auto report_fallback = [&] {
    const auto& ls = learning->learning_status();
    if (ls.fallback == was_fallback) return;
    was_fallback = ls.fallback;
    const bool log = fallback_log.switched(ls.step);
    if (ls.fallback) {
      const char* why = ls.fallback_reason == sim::FallbackReason::kLearnerLost ? learner->lost_reason()
                                                                                 : sim::to_string(ls.fallback_reason);
      if (log)
        spdlog::warn("step {}: ESN compensation off, flying the base law ({}){}", ls.step, why,
                     fallback_log.skipped_suffix());
      node.running(std::string("fallback to the base law: ") + why);
    } else {
      if (log)
        spdlog::info("step {}: fresh valid snapshots again, ESN compensation back on (v{}){}", ls.step,
                     ls.applied_version, fallback_log.skipped_suffix());
      node.running();
    }
  };
  // One state at a time; a synchronous controller holds a taken state until the
  // learner's answer to it is in (or the wait runs out, on the main thread).
  std::optional<trustfly_VehicleState> held;
  auto held_at = Clock::now(), last_sample = held_at;
  service::Node::Steps role;
  role.step = [&](bool on_main) {
    step.take_reference();
    while (next_step <= last_step) {
      if (!held) {
        const auto taken = state_reader.take_each(
            [&](const trustfly_VehicleState& m, const dds_sample_info_t&) {
              if (step.accept(m)) held = m;
            },
            1);
        if (taken == 0) break;
        if (!held) continue;  // refused
        held_at = last_sample = Clock::now();
        if (realtime) step.state_on_time();
      }
      if (learner) {
        learning->set_step(held->step);
        learner->take();
        if (sync && !learner->answered(held->step)) {
          if (!on_main || Clock::now() - held_at <= timeout) break;  // its answer is not in yet
          learner->on_wait_timeout();
        }
      }
      if (learner) learning->set_learner_alive(learner->alive(held->step));
      step.answer(*held, held_at);
      if (learning) report_fallback();
      node.progress(held->step, held->sim_time_s);
      if (next_step == 0) node.running();
      next_step = held->step + 1;
      held.reset();
      if (node.writes_pending()) break;  // the rest after the main thread has sent it
    }
  };
  role.done = [&] { return next_step > last_step; };
  role.watch = [&](bool input) {
    if (realtime && step.last_state()) {
      const auto missed = state_reader.deadline_missed_status();
      const bool late = Clock::now() - last_sample > step.state_deadline();
      if (missed.total_count_change > 0 || (late && !input))
        step.deadline_missed(missed.total_count_change > 0 ? static_cast<std::uint32_t>(missed.total_count_change) : 1u);
      if (!input && step.failsafe_active()) {
        step.repeat_failsafe();  // keep flying the failsafe at the control rate
        return false;
      }
    }
    if (!input && !held && Clock::now() - last_sample > timeout)
      throw std::runtime_error("no sample on topic '" + std::string(state_reader.spec().name) + "' for " +
                               std::to_string(spec.peer_timeout_s + 5.0) + " s");
    return true;
  };
  if (realtime)
    role.wake_interval = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(spec.control_period_s));
  node.wake_on(state_reader);
  if (sync) learner->wake(node);
  node.run_steps(std::move(role));
  node.finish("scenario ended", step.command_writer(), step.status_writer());

  const sim::LatencySummary latency = step.latency();
  spdlog::info("loop latency state -> command p50 {:.1f} us, p99 {:.1f} us, max {:.1f} us ({} states); {} writes "
               "waited for the main thread",
               latency.p50_s * 1e6, latency.p99_s * 1e6, latency.max_s * 1e6, latency.count, node.writes_deferred());
  if (learning) {
    const auto& ls = learning->learning_status();
    spdlog::info("answered {} states; {} deadline misses; snapshots: {} applied, {} rejected, {} fallbacks{}; "
                 "scenario ended, {}",
                 next_step, step.deadline_misses(), ls.snapshots_applied, ls.snapshots_rejected, ls.fallbacks,
                 fallback_log.skipped_suffix(), was_fallback ? "on the base law" : "compensating");
    controller::log_refusals(ls, learner ? &learner->snapshots() : nullptr, learner ? &learner->adoption() : nullptr,
                             learner ? learner->reports() : nullptr);
  } else {
    spdlog::info("answered {} states; {} deadline misses; scenario ended", next_step, step.deadline_misses());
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
