#include "tf/sim/roles.hpp"

#include <cmath>
#include <stdexcept>

#include "tf/dynamics/motor_lag.hpp"

#include "tf/trajectory/hover.hpp"

namespace tf::sim {

// --- plant ---------------------------------------------------------------------------


PlantRole::PlantRole(const ScenarioSpec& spec, std::uint64_t run_seed, EstimatorPlacement estimator_placement)
    : control_period_s_(spec.control_period_s),
      nominal_mass_kg_(spec.vehicle.mass_kg),
      plant_(spec.vehicle, spec.initial_state, spec.plant),
      state_source_(spec.state_source) {
  if (spec.sensors) sensors_.emplace(*spec.sensors, sensor_seed(run_seed));
  if (state_source_ == StateSource::kEstimated) {
    imu_ticks_per_step_ = imu_ticks_per_control_period(spec);
    sensor_suite_.emplace(*spec.sensor_suite, sensor_suite_seed(run_seed));
    batch_.imu.reserve(imu_ticks_per_step_);
    if (estimator_placement == EstimatorPlacement::kInPlant) estimator_.emplace(spec, run_seed);
    sample_sensors(0);
    batch_.rotor_speed_radps = plant_.rotor_speed_radps();
    batch_.on_ground = plant_.on_ground();
    if (estimator_) estimator_->consume(batch_);
  }
  measure();
}

void PlantRole::sample_sensors(std::uint64_t tick) {
  sensor_suite_->sample(tick, plant_.state(), plant_.specific_force_body_mps2());
  batch_.imu.push_back(sensor_suite_->imu());
  for (const auto& z : sensor_suite_->delivered()) batch_.aiding.push_back({tick, z});
}

void PlantRole::measure() {
  if (state_source_ == StateSource::kTruth) {
    measured_ = plant_.state();
    measured_specific_force_ = plant_.specific_force_body_mps2();
  } else if (state_source_ == StateSource::kEstimated) {
    measured_ = estimator_ ? estimator_->estimate() : dynamics::RigidBodyState{};
  } else if (sensors_) {
    const auto m = sensors_->measure(plant_.state(), plant_.specific_force_body_mps2());
    measured_ = m.state;
    measured_specific_force_ = m.specific_force_body_mps2;
  } else {
    measured_ = plant_.state();
    measured_specific_force_ = plant_.specific_force_body_mps2();
  }
}

VehicleStateExtras PlantRole::truth_extras() const {
  VehicleStateExtras e;
  const auto& g = plant_.vehicle().gravity_mps2;
  e.acceleration_ned_mps2 = plant_.state().R_ned_from_body * plant_.specific_force_body_mps2() +
                            Eigen::Vector3d(0, 0, g);
  e.rotor_speed_radps = plant_.rotor_speed_radps();
  e.mass_kg = plant_.mass_kg();
  e.on_ground = plant_.on_ground();
  return e;
}

VehicleStateExtras PlantRole::measured_extras() const {
  VehicleStateExtras e;
  const auto& g = plant_.vehicle().gravity_mps2;
  if (estimator_) return estimator_->extras();
  e.acceleration_ned_mps2 = measured_.R_ned_from_body * measured_specific_force_ + Eigen::Vector3d(0, 0, g);
  e.rotor_speed_radps = plant_.rotor_speed_radps();
  e.mass_kg = nominal_mass_kg_;  // what the vehicle believes, not the scheduled truth
  e.on_ground = plant_.on_ground();
  return e;
}

void PlantRole::advance(const dynamics::RotorSpeeds& command_radps, const dynamics::DisturbanceInput& disturbance) {
  if (sensor_suite_) {
    const double imu_period_s = control_period_s_ / static_cast<double>(imu_ticks_per_step_);
    batch_.clear();
    for (std::uint64_t i = 0; i < imu_ticks_per_step_; ++i) {
      plant_.step(imu_period_s, command_radps, disturbance);
      sample_sensors(++imu_tick_);
    }
    batch_.rotor_speed_radps = plant_.rotor_speed_radps();
    batch_.on_ground = plant_.on_ground();
    if (estimator_) estimator_->consume(batch_);
  } else {
    plant_.step(control_period_s_, command_radps, disturbance);
  }
  ++step_;
  measure();
}

// --- disturbance ---------------------------------------------------------------------

DisturbanceRole::DisturbanceRole(const ScenarioSpec& spec, std::uint64_t run_seed)
    : control_period_s_(spec.control_period_s), set_(spec.ground_effect), switches_(spec.ground_effect_switches) {
  for (const auto& source : spec.disturbances) set_.add(source.name, source.make());
  set_.reseed(disturbance_seed(run_seed));
}

const DisturbanceWrench& DisturbanceRole::compute(double time_s, const dynamics::RigidBodyState& truth) {
  // Switches scheduled at or before t_k apply to step k (half a period of slack absorbs
  // the rounding of k * Ts).
  while (next_switch_ < switches_.size() && switches_[next_switch_].time_s <= time_s + 0.5 * control_period_s_) {
    set_.set_ground_effect_model(switches_[next_switch_].model);
    ++next_switch_;
  }
  set_.step(time_s, control_period_s_, truth, sample_);
  wrench_.total = sample_.total;
  wrench_.ground_effect_model = sample_.ground_effect_model;
  wrench_.components.resize(sample_.components.size());
  for (std::size_t i = 0; i < sample_.components.size(); ++i) {
    wrench_.components[i].source = sample_.components[i].name;
    wrench_.components[i].force_ned_N = sample_.components[i].output.force_ned_N;
    wrench_.components[i].torque_body_Nm = sample_.components[i].output.torque_body_Nm;
  }
  return wrench_;
}

// --- controller ----------------------------------------------------------------------

dynamics::ThrustTorque applied_wrench(const dynamics::Mixer& mixer, const dynamics::RotorSpeeds& commanded_radps) {
  // From the speeds rather than from the allocator's squared speeds: the speeds are what
  // the ActuatorCommand carries, so a learner service gets the same bits.
  return mixer.thrust_torque(commanded_radps);
}

ControllerRole::ControllerRole(const ScenarioSpec& spec, const std::string& controller_name, std::uint64_t run_seed,
                               LearnerPlacement learner)
    : name_(controller_name), trajectory_(spec.trajectory), mixer_(spec.vehicle),
      rotor_(spec.vehicle.rotor),
      allocator_(mixer_, spec.vehicle.rotor.min_speed_radps, spec.vehicle.rotor.max_speed_radps),
      open_loop_radps_(spec.controllers.open_loop_rotor_speed_radps) {
  if (!trajectory_) throw std::invalid_argument("scenario '" + spec.name + "' has no trajectory");
  if (name_ != "none") {
    if (!spec.controllers.make) throw std::invalid_argument("scenario '" + spec.name + "' defines no controllers");
    if (spec.controllers.make_for_run) {
      const ControllerContext context{run_seed, spec.control_period_s, learner == LearnerPlacement::kExternal,
                                      spec.controllers.residual_model_path, spec.controllers.offline_readout_path};
      controller_ = spec.controllers.make_for_run(name_, context);
    } else {
      controller_ = spec.controllers.make(name_);
    }
    learning_ = dynamic_cast<LearningController*>(controller_.get());
    residual_model_ = dynamic_cast<const ResidualModelController*>(controller_.get());
  }
  command_.controller_id = name_;
  last_valid_.rotor_speed_radps = dynamics::hover_rotor_speeds(spec.vehicle, spec.vehicle.mass_kg);
  last_valid_.thrust_torque = mixer_.thrust_torque(last_valid_.rotor_speed_radps);
}

bool ControllerRole::command_in_range(const dynamics::ThrustTorque& wanted,
                                      const dynamics::RotorSpeeds& rotor_speed_radps) const {
  return std::isfinite(wanted.thrust_N) && wanted.torque_body_Nm.allFinite() &&
         dynamics::rotor_command_in_range(rotor_, rotor_speed_radps);
}

const control::ControllerStatus* ControllerRole::status() const {
  return controller_ ? &controller_->status() : nullptr;
}

const ActuatorCommand& ControllerRole::compute(double time_s, const dynamics::RigidBodyState& measured,
                                                       const trajectory::ReferencePoint* external,
                                                       const Eigen::Vector3d* measured_acceleration_ned_mps2) {
  reference_ = external ? *external : trajectory_->sample(time_s);
  if (!controller_) {
    command_.rotor_speed_cmd_radps = open_loop_radps_;
    command_.thrust_torque = mixer_.thrust_torque(open_loop_radps_);
    command_.mode = ControlMode::kOpenLoop;
    return command_;
  }
  const double dt_s = last_time_s_ ? time_s - *last_time_s_ : 0.0;
  last_time_s_ = time_s;
  if (learning_ && measured_acceleration_ned_mps2) learning_->record_measured_acceleration(*measured_acceleration_ned_mps2);
  const dynamics::ThrustTorque wanted = controller_->update(measured, reference_, dt_s);
  allocation_ = allocator_.allocate(wanted);
  // The last line of defence, whatever the law: a command that is not finite or not
  // within the rotor limits is never sent; the last valid one (hover before the first)
  // goes out instead, and the count says so.
  if (command_in_range(wanted, allocation_.rotor_speed_radps)) {
    command_.thrust_torque = wanted;
    command_.rotor_speed_cmd_radps = allocation_.rotor_speed_radps;
    last_valid_ = {wanted, allocation_.rotor_speed_radps};
  } else {
    ++commands_replaced_;
    command_.thrust_torque = last_valid_.thrust_torque;
    command_.rotor_speed_cmd_radps = last_valid_.rotor_speed_radps;
  }
  // The learner labels the next interval with what the rotors were told to produce.
  if (learning_) learning_->record_applied(applied_wrench(mixer_, command_.rotor_speed_cmd_radps));
  command_.mode =
      reference_.mode == trajectory::ReferenceMode::kAttitude ? ControlMode::kAttitude : ControlMode::kPosition;
  return command_;
}

}  // namespace tf::sim
