#pragma once
// Closed-loop harness for the control tests: controller -> PriorityAllocator -> Plant
// (tf::dynamics), the reference sampled at the control instants.
#include <functional>

#include "tf/control/allocation.hpp"
#include "tf/control/controller.hpp"
#include "tf/dynamics/plant.hpp"
#include "tf/dynamics/presets.hpp"
#include "tf/trajectory/trajectory.hpp"

namespace tf::control::testing {

/// A copy of `base` turned into a test rig with ideal actuators: no motor lag, no drag,
/// rotor speeds from 0 to the plant's largest limit, 10 m arms and a yaw coefficient of
/// 10 m (c_Q = 10 c_T), so every torque the tests command fits into the rotor box at
/// the commanded collective and the realised wrench equals the commanded one exactly
/// (the inverse mixer is exact).
inline dynamics::VehicleParams ideal_actuators(dynamics::VehicleParams base) {
  base.moment_arm_m = 10.0;
  base.rotor.torque_coefficient_Nm_per_radps2 = 10.0 * base.rotor.thrust_coefficient_N_per_radps2;
  base.rotor.time_constant_up_s = 0.0;
  base.rotor.time_constant_down_s = 0.0;
  base.rotor.min_speed_radps = 0.0;
  base.rotor.max_speed_radps = 1e5;  // the largest the plant accepts
  base.drag = dynamics::DragParams{};
  return base;
}

inline dynamics::RigidBodyState hover_state(const Eigen::Vector3d& position_ned_m,
                                            const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  dynamics::RigidBodyState x;
  x.position_ned_m = position_ned_m;
  x.R_ned_from_body = R;
  return x;
}

struct StepRecord {
  double time_s = 0.0;
  dynamics::RigidBodyState state;  ///< state the controller saw
  trajectory::ReferencePoint reference;
  dynamics::ThrustTorque command;
  AllocationResult allocation;
};

/// Runs `steps` control periods of dt_s. `on_step` (optional) sees every step after the
/// controller update and before the plant step; `disturbance` is held constant.
inline void run_closed_loop(Controller& controller, dynamics::Plant& plant,
                            const trajectory::Trajectory& reference, double dt_s, int steps,
                            const std::function<void(const StepRecord&)>& on_step = {},
                            const dynamics::DisturbanceInput& disturbance = {}) {
  const dynamics::VehicleParams& v = plant.vehicle();
  const PriorityAllocator allocator(plant.mixer(), v.rotor.min_speed_radps, v.rotor.max_speed_radps);
  for (int k = 0; k < steps; ++k) {
    StepRecord rec;
    rec.time_s = plant.time_s();
    rec.state = plant.state();
    rec.reference = reference.sample(rec.time_s);
    rec.command = controller.update(rec.state, rec.reference, k == 0 ? 0.0 : dt_s);
    rec.allocation = allocator.allocate(rec.command);
    if (on_step) on_step(rec);
    plant.step(dt_s, rec.allocation.rotor_speed_radps, disturbance);
  }
}

}  // namespace tf::control::testing
