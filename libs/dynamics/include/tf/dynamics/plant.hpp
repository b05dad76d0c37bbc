#pragma once
// The 6-DoF quadrotor plant: rotor commands held over a control period, sub-stepped at
// the physics rate with RKMK4 (rkmk4.hpp) on (2.1), with the exact first-order motor lag
// (motor_lag.hpp), the mixer (2.4), drag and ground effect (plant_model.hpp), ground
// contact (ground_contact.hpp) and scheduled mass/inertia changes (mass_schedule.hpp).
// Deterministic: the same inputs give bit-identical states.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "tf/dynamics/ground_contact.hpp"
#include "tf/dynamics/mass_schedule.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/dynamics/rigid_body.hpp"
#include "tf/dynamics/types.hpp"
#include "tf/dynamics/vehicle_params.hpp"
#include "tf/params/fields.hpp"

namespace tf::dynamics {

struct PlantOptions {
  /// Longest physics step, s. Each control period is split into
  /// ceil(period / physics_step_max_s) equal steps. At most 1e-3 (physics >= 1 kHz).
  double physics_step_max_s = 1e-3;
  GroundContactParams ground_contact;
  MassPropertiesSchedule mass_schedule;
  /// Rotor speeds at t = 0 (clamped to the limits). Unset: hover speeds for the initial
  /// mass if the vehicle starts airborne, the minimum speed if it starts on the ground.
  std::optional<RotorSpeeds> initial_rotor_speed_radps;

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// The scenario file's top-level plant keys.
inline constexpr params::Field<PlantOptions> kPlantFields[] = {
    {"physics_step_s", "s", &PlantOptions::physics_step_max_s, params::closed(1e-6, 1e-3),
     "longest physics step (physics at >= 1 kHz); each control period is split into equal steps"},
};

/// True when the disturbance is one Plant::step() accepts (finite; thrust ratio in
/// [0, 100]). A service that receives one that is not refuses it instead of dying.
bool disturbance_in_range(const DisturbanceInput& disturbance);

class Plant {
 public:
  /// Validates vehicle and options (std::invalid_argument). Time starts at 0 s; schedule
  /// entries at t = 0 apply immediately. An initial state with z >= -contact_tolerance_m
  /// is put at rest on the ground (see resting_state()). Throws if the initial state is
  /// not finite or R is not a rotation (|R^T R - I| > 1e-9, det < 0).
  Plant(const VehicleParams& vehicle, const RigidBodyState& initial_state, PlantOptions options = {});

  /// Advances by control_period_s (in (0, 10] s) with commanded_rotor_speed_radps (held,
  /// clamped to the rotor limits) and the disturbance held over the period.
  void step(double control_period_s, const RotorSpeeds& commanded_rotor_speed_radps,
            const DisturbanceInput& disturbance);

  const RigidBodyState& state() const { return state_; }
  const RotorSpeeds& rotor_speed_radps() const { return rotor_speed_radps_; }
  /// The last command after clamping to the rotor limits.
  const RotorSpeeds& commanded_rotor_speed_radps() const { return commanded_rotor_speed_radps_; }
  /// Rotor thrust and torques (2.4) at the current rotor speeds, before ground effect.
  ThrustTorque rotor_thrust_torque() const { return mixer_.thrust_torque(rotor_speed_radps_); }
  double time_s() const { return time_s_; }
  std::uint64_t physics_step_count() const { return physics_step_count_; }

  /// Resting on the ground (before take-off, or after a touch-down).
  bool on_ground() const { return on_ground_; }
  /// On the ground after a soft landing (true from the landing until the next take-off).
  bool landed() const { return landed_; }
  std::uint64_t landing_count() const { return landing_count_; }
  /// The first crash (a touch-down too fast or too tilted, GroundContactParams), if any.
  const std::optional<Crash>& crash() const { return crash_; }
  /// Contact events that happened during the last step() call, in time order.
  const std::vector<ContactEvent>& contact_events() const { return contact_events_; }

  double mass_kg() const { return mass_.mass_kg; }
  const Eigen::Matrix3d& inertia_kgm2() const { return mass_.inertia_kgm2; }
  const MassProperties& mass_properties() const { return mass_; }
  const VehicleParams& vehicle() const { return vehicle_; }
  const Mixer& mixer() const { return mixer_; }

  /// Accelerometer truth at the end of the last step: R^T (v' - g e3), body frame, m/s^2.
  /// On the ground v' = 0 (the ground carries the weight).
  const Eigen::Vector3d& specific_force_body_mps2() const { return specific_force_body_mps2_; }

  /// The plant vector field at an arbitrary state with the current mass properties.
  StateDerivative derivative(const RigidBodyState& x, const RotorSpeeds& rotor_speed_radps,
                             const DisturbanceInput& disturbance) const;

 private:
  void advance_to(double target_time_s, const DisturbanceInput& disturbance);
  void integrate(double step_s, const DisturbanceInput& disturbance);
  void apply_due_mass_changes(double up_to_time_s);
  void touch_down(double time_s);
  void update_specific_force(const DisturbanceInput& disturbance);

  VehicleParams vehicle_;
  PlantOptions options_;
  Mixer mixer_;
  MassProperties mass_;
  RigidBodyState state_;
  RotorSpeeds rotor_speed_radps_{};
  RotorSpeeds commanded_rotor_speed_radps_{};
  double time_s_ = 0.0;
  std::uint64_t physics_step_count_ = 0;
  std::size_t next_mass_change_ = 0;
  bool on_ground_ = false;
  bool landed_ = false;
  std::uint64_t landing_count_ = 0;
  std::optional<Crash> crash_;
  std::vector<ContactEvent> contact_events_;
  Eigen::Vector3d specific_force_body_mps2_ = Eigen::Vector3d::Zero();
};

}  // namespace tf::dynamics
