#include "vehicle_learner.hpp"

#include <stdexcept>

#include <spdlog/spdlog.h>

#include "tf/bridge/messages.hpp"
#include "tf/bridge/snapshot.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/sim/roles.hpp"

namespace tf::learner {
namespace {

esn::StateSample sample_of(const trustfly_VehicleState& m) {
  const Eigen::Vector3d measured_acceleration_ned_mps2(m.acceleration_ned_mps2[0], m.acceleration_ned_mps2[1],
                                                       m.acceleration_ned_mps2[2]);
  return sim::esn_state_sample(m.step, bridge::rigid_body_state(m), measured_acceleration_ned_mps2);
}

std::unique_ptr<VehicleFilters> filters_for(const VehicleLearner::Setup& setup) {
  return setup.own_filters ? std::make_unique<VehicleFilters>(setup.spec.vehicle_id) : nullptr;
}

}  // namespace

VehicleFilters::VehicleFilters(std::uint32_t vehicle_id) : scope(std::make_shared<dds::VehicleScope>(vehicle_id)) {
  states.scope = scope;
  commands.scope = scope;
  state_filter = dds::scoped_filter_of<trustfly_VehicleState>(states);
  command_filter = dds::scoped_filter_of<trustfly_ActuatorCommand>(commands);
}

VehicleLearner::VehicleLearner(service::Node& node, Setup setup)
    : node_(node),
      setup_(std::move(setup)),
      spec_(setup_.spec),
      params_(sim::learning_params_for_run(spec_.controllers,
                                           sim::ControllerContext{setup_.seed, spec_.control_period_s, true})),
      learner_(esn::LearnerConfig{params_.reservoir, params_.readout, params_.model}),
      mixer_(spec_.vehicle),
      filters_(filters_for(setup_)),
      io_(node, spec_, filters_ ? &filters_->state_filter : nullptr, filters_ ? &filters_->command_filter : nullptr),
      // Real time: a state whose command is not in after one period is trained with the
      // newest older command (the plant held it too). Lockstep: wait for it.
      command_patience_(node.realtime() ? std::chrono::duration_cast<std::chrono::nanoseconds>(
                                              std::chrono::duration<double>(spec_.control_period_s))
                                        : node.peer_timeout()),
      checks_(spec_, node.realtime(), *setup_.heartbeat, setup_.mode_detail) {
  if (setup_.heartbeat == nullptr) throw std::logic_error("VehicleLearner: no heartbeat");
}

void VehicleLearner::log_start(const std::string& mode, std::uint32_t domain_id) const {
  spdlog::info(
      "vehicle {}: scenario '{}', seed {}, reservoir {} x {} ({} features, fingerprint {:016x}), window {}, "
      "{} mode, DDS domain {}",
      spec_.vehicle_id, spec_.name, setup_.seed, params_.reservoir.layer_count, params_.reservoir.units_per_layer,
      learner_.feature_count(), learner_.fingerprint(), params_.readout.window_samples, mode, domain_id);
}

// States first: a command is checked against the newest state (bridge::ReceivedInputs).
void VehicleLearner::drain() {
  const std::size_t states = io_.states.take_each([&](const trustfly_VehicleState& m, const dds_sample_info_t&) {
    if (checks_.accept(m, "state", running_)) pairing_.add_state(sample_of(m), m.sim_time_s);
  });
  io_.commands.take_each([&](const trustfly_ActuatorCommand& m, const dds_sample_info_t&) {
    if (!checks_.accept(m, "command", running_)) return;
    const dynamics::ThrustTorque w = sim::applied_wrench(mixer_, bridge::actuator_command(m).rotor_speed_cmd_radps);
    pairing_.add_command(m.step, esn::AppliedWrench{w.thrust_N, w.torque_body_Nm});
  });
  if (states > 0) last_input_ = Clock::now();
}

// Learns from one state and its command, publishes; true after the scenario's last state.
bool VehicleLearner::learn(const StatePairing::Pair& pair) {
  if (!pair.exact && pair.state.step > 0) ++inexact_;
  const auto t0 = Clock::now();
  const esn::LearnerStepResult& r = learner_.step(pair.state, pair.applied);
  const double step_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const bridge::Stamp stamp{spec_.vehicle_id, pair.state.step, pair.sim_time_s, core::wall_time_ns()};
  if (r.trained) ++trained_;
  if (r.trained) last_step_time_s_ = step_time_s;
  // Publish the newest readout unless the next state is already in (it retrains at once).
  drain();
  const std::uint64_t last_step = spec_.step_count();
  const bool due = learner_.version() >= published_version_ + setup_.snapshot_interval ||
                   (learner_.version() > published_version_ && pair.state.step >= last_step);
  if (due && !pairing_.has_state()) {
    const esn::SnapshotView snapshot = learner_.snapshot_view();
    const auto& report = learner_.last_train_report();
    const bridge::SnapshotStats stats{static_cast<std::uint32_t>(report.samples), report.residual_rms,
                                      report.condition_number, last_step_time_s_};
    // The snapshot before the residual report that announces it (see main.cpp).
    node_.write(io_.weights, bridge::to_message(stamp, snapshot, stats));
    published_version_ = learner_.version();
    ++published_;
  }
  bridge::ResidualReport report;
  report.prediction = r.prediction;
  report.label_valid = r.label.valid;
  report.label = r.label.label;
  report.snapshot_version = published_version_;
  node_.write(io_.residuals, bridge::to_message(stamp, report));
  ++processed_;
  setup_.heartbeat->set_progress(pair.state.step, pair.sim_time_s);
  if (!running_) {
    spdlog::info("vehicle {}: first state: step {}", spec_.vehicle_id, pair.state.step);
    running_ = true;
    setup_.heartbeat->set_state(trustfly_SERVICE_STATE_RUNNING, setup_.mode_detail + checks_.tail());
  }
  return pair.state.step >= last_step;
}

void VehicleLearner::step() {
  while (!finished_ && !node_.writes_pending()) {
    drain();
    if (!pairing_.has_state()) break;
    if (pairing_.front_step() != front_step_) {
      front_step_ = pairing_.front_step();
      front_since_ = Clock::now();
    }
    // Real time: a state whose command is late is learned with the newest older one.
    const bool give_up = node_.realtime() && Clock::now() - front_since_ > command_patience_;
    const auto pair = pairing_.next(give_up);
    if (!pair) break;  // its command is not in yet
    finished_ = learn(*pair);
  }
}

void VehicleLearner::watch() {
  if (finished_) return;
  const auto now = Clock::now();
  if (!pairing_.has_state() && now - last_input_ > node_.silence_timeout())
    throw std::runtime_error(
        "vehicle " + std::to_string(spec_.vehicle_id) + ": no sample on topic '" + std::string(io_.states.spec().name) +
        "' for " + std::to_string(spec_.peer_timeout_s + 5.0) + " s, after " + std::to_string(processed_) + " states");
  if (!node_.realtime() && pairing_.has_state() && pairing_.front_step() == front_step_ &&
      now - front_since_ > command_patience_)
    throw std::runtime_error("vehicle " + std::to_string(spec_.vehicle_id) + ": no command of step " +
                             std::to_string(front_step_ - 1) +
                             " on topic 'trustfly/actuator/command' (the controller) within the peer timeout");
}

void VehicleLearner::drain_writers() { node_.drain(io_.weights, io_.residuals); }

void VehicleLearner::finish(bool stopped, std::uint64_t writes_deferred) {
  // A scoped participant counts for its readers; own filters count for this vehicle's.
  const std::uint64_t foreign =
      filters_ ? filters_->foreign_dropped() : node_.participant().foreign_vehicle_samples_dropped();
  setup_.heartbeat->set_state(trustfly_SERVICE_STATE_FINISHED, std::string(stopped ? "stopped" : "scenario ended") +
                                                                   setup_.finished_note +
                                                                   dds::foreign_vehicle_note(foreign) + checks_.tail());
  spdlog::info(
      "vehicle {}: learned from {} states ({} without their own command), {} retrains, {} snapshots "
      "published (the others superseded before they were sent), last version {}; {} writes waited for the "
      "main thread; {}",
      spec_.vehicle_id, processed_, inexact_, trained_, published_, learner_.version(), writes_deferred,
      checks_.summary());
}

}  // namespace tf::learner
