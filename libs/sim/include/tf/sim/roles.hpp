#pragma once
// The three roles of one lockstep step, shared by the embedded runner and the DDS
// services, so both compute exactly the same thing in the same order:
//
//   step k at t_k = k Ts:
//     PlantRole        publishes truth_k and measured_k
//     DisturbanceRole  wrench_k      = f(t_k, truth_k), then advances its filters by Ts
//     ControllerRole   command_k     = g(t_k, measured_k, reference(t_k))
//     PlantRole        integrates [t_k, t_k + Ts] with command_k and wrench_k
//
// "measured" is what the controllers fly on (ScenarioSpec::state_source): the truth, the
// `sensors` model's output, or the estimator's estimate. With the estimator the plant
// integrates Ts in IMU periods and samples the sensor suite after each; the batch of a
// period goes to the EstimatorRole (estimator_role.hpp), inside the plant role (embedded
// runner) or in the trustfly-estimator service (EstimatorPlacement::kExternal).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "tf/sim/step_values.hpp"
#include "tf/control/allocation.hpp"
#include "tf/control/controller.hpp"
#include "tf/disturbance/disturbance_set.hpp"
#include "tf/dynamics/plant.hpp"
#include "tf/dynamics/sensors.hpp"
#include "tf/sensors/sensor_suite.hpp"
#include "tf/sim/estimator_role.hpp"
#include "tf/sim/learning_controller.hpp"
#include "tf/sim/residual_model_controller.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::sim {

/// Where the filter of `state_source: estimated` runs.
enum class EstimatorPlacement {
  kInPlant,   ///< the plant role owns the EstimatorRole: measured() is the estimate
  kExternal,  ///< another process (trustfly-estimator) consumes sensor_batch()
};

class PlantRole {
 public:
  PlantRole(const ScenarioSpec& spec, std::uint64_t run_seed,
            EstimatorPlacement estimator_placement = EstimatorPlacement::kInPlant);

  std::uint64_t step() const { return step_; }
  double time_s() const { return plant_.time_s(); }
  const dynamics::RigidBodyState& truth() const { return plant_.state(); }
  const dynamics::RigidBodyState& measured() const { return measured_; }
  VehicleStateExtras truth_extras() const;
  /// With the estimator, acceleration_ned_mps2 is the mean of its bias-corrected
  /// accelerometer (rotated to NED, plus gravity) over the last control period: what the
  /// specific-force labels of the learner use.
  VehicleStateExtras measured_extras() const;
  const dynamics::Plant& plant() const { return plant_; }
  /// The in-plant estimator (`state_source: estimated`, kInPlant), or nullptr.
  const EstimatorRole* estimator() const { return estimator_ ? &*estimator_ : nullptr; }
  /// The sensor batch of the current step (`state_source: estimated`), or nullptr. With
  /// kExternal it is what the plant publishes instead of a measured state, and
  /// measured() is a zero state.
  const sensors::SensorBatch* sensor_batch() const { return sensor_suite_ ? &batch_ : nullptr; }

  /// Integrates one control period with the command and the disturbance of this step.
  void advance(const dynamics::RotorSpeeds& command_radps, const dynamics::DisturbanceInput& disturbance);

 private:
  void measure();
  void sample_sensors(std::uint64_t tick);
  double control_period_s_;
  double nominal_mass_kg_;
  dynamics::Plant plant_;
  StateSource state_source_;
  std::optional<dynamics::SensorModel> sensors_;
  std::optional<sensors::SensorSuite> sensor_suite_;
  sensors::SensorBatch batch_;
  std::uint64_t imu_tick_ = 0;
  std::optional<EstimatorRole> estimator_;
  std::uint64_t imu_ticks_per_step_ = 0;
  dynamics::RigidBodyState measured_;
  Eigen::Vector3d measured_specific_force_ = Eigen::Vector3d::Zero();
  std::uint64_t step_ = 0;
};

class DisturbanceRole {
 public:
  DisturbanceRole(const ScenarioSpec& spec, std::uint64_t run_seed);

  /// The wrench for step k at t_k from the true state; advances the sources by Ts.
  const DisturbanceWrench& compute(double time_s, const dynamics::RigidBodyState& truth);
  /// Run-time switch (ground-effect selection topic); takes effect from the next step.
  void select_ground_effect(disturbance::GroundEffectModel model) { set_.set_ground_effect_model(model); }

 private:
  double control_period_s_;
  disturbance::DisturbanceSet set_;
  std::vector<GroundEffectSwitch> switches_;
  std::size_t next_switch_ = 0;
  disturbance::DisturbanceSample sample_;
  DisturbanceWrench wrench_;
};

/// What the learning controller's learner sees as the wrench applied over a control
/// interval: the thrust and torques of the rotor speeds commanded after allocation,
/// through the mixer (2.4). The controller (record_applied) and a learner service
/// (from ActuatorCommand.rotor_speed_cmd_radps) compute it with this one function, so
/// their labels (5.5) agree bit for bit.
dynamics::ThrustTorque applied_wrench(const dynamics::Mixer& mixer, const dynamics::RotorSpeeds& commanded_radps);

/// Where the learning controller's readout is trained.
enum class LearnerPlacement {
  kInProcess,  ///< the controller's own learner (embedded runner, `trustfly sim`)
  kExternal,   ///< a learner service; snapshots arrive through offer_snapshot()
};

class ControllerRole {
 public:
  /// controller_name: "none", or a name the scenario's controller factory knows.
  /// run_seed reaches controllers with their own random stream (the ESN reservoir,
  /// through ControllerContext); the two-argument form flies the scenario's first seed.
  ControllerRole(const ScenarioSpec& spec, const std::string& controller_name, std::uint64_t run_seed,
                 LearnerPlacement learner = LearnerPlacement::kInProcess);
  ControllerRole(const ScenarioSpec& spec, const std::string& controller_name)
      : ControllerRole(spec, controller_name, spec.seed) {}

  /// The command for step k from the measured state at t_k. `external` replaces the
  /// scenario trajectory when present (offboard reference). measured_acceleration_ned_mps2:
  /// the measured stream's acceleration (PlantRole::measured_extras), for a learner with
  /// specific-force labels.
  const ActuatorCommand& compute(double time_s, const dynamics::RigidBodyState& measured,
                                         const trajectory::ReferencePoint* external = nullptr,
                                         const Eigen::Vector3d* measured_acceleration_ned_mps2 = nullptr);

  const trajectory::ReferencePoint& reference() const { return reference_; }
  const control::ControllerStatus* status() const;
  const std::string& name() const { return name_; }
  /// How the last command was allocated to the rotors (saturation, scales).
  const control::AllocationResult& allocation() const { return allocation_; }
  /// The learning controller (`esn`, `adaptive+esn`), or nullptr for other laws.
  const LearningController* learning() const { return learning_; }
  /// The same, for the service that feeds it snapshots and the learner's health.
  LearningController* learning() { return learning_; }
  /// The offline residual-model controller (`fnn`), or nullptr for other laws.
  const ResidualModelController* residual_model() const { return residual_model_; }
  /// Commands of the law that were not finite or not within the rotor limits, and were
  /// replaced by the last valid command (hover speeds before the first).
  std::uint64_t commands_replaced() const { return commands_replaced_; }

 private:
  struct ValidCommand {
    dynamics::ThrustTorque thrust_torque;
    dynamics::RotorSpeeds rotor_speed_radps{};
  };
  bool command_in_range(const dynamics::ThrustTorque& wanted, const dynamics::RotorSpeeds& rotor_speed_radps) const;

  std::string name_;
  std::shared_ptr<const trajectory::Trajectory> trajectory_;
  std::unique_ptr<control::Controller> controller_;
  LearningController* learning_ = nullptr;  ///< controller_ if it learns (gets the applied wrench)
  const ResidualModelController* residual_model_ = nullptr;  ///< controller_ if it is `fnn`
  dynamics::Mixer mixer_;
  dynamics::RotorParams rotor_;
  control::PriorityAllocator allocator_;
  dynamics::RotorSpeeds open_loop_radps_;
  control::AllocationResult allocation_;
  std::optional<double> last_time_s_;
  trajectory::ReferencePoint reference_;
  ActuatorCommand command_;
  ValidCommand last_valid_;
  std::uint64_t commands_replaced_ = 0;
};

}  // namespace tf::sim
