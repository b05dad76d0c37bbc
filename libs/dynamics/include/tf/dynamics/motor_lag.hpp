#pragma once
// First-order motor lag with separate time constants for speeding up and slowing down:
//   omega_i' = (omega_cmd,i - omega_i) / tau_i,  tau_i = tau_up if omega_cmd,i > omega_i else tau_down.
// The command is held over a control period, so each rotor approaches it monotonically
// from one side and tau_i does not change inside the period. The lag is therefore a
// linear ODE with a constant input and is integrated exactly:
//   omega_i(t0 + s) = omega_cmd,i + (omega_i(t0) - omega_cmd,i) exp(-s / tau_i).
// The plant evaluates this closed form at the RK4 nodes, which keeps the coupled method
// of order 4 (the rotor speed is a known smooth function of time inside a step).
#include <cmath>

#include "tf/dynamics/types.hpp"
#include "tf/dynamics/vehicle_params.hpp"

namespace tf::dynamics {

/// Clamps each command to [min_speed_radps, max_speed_radps]. Throws
/// std::invalid_argument if a command is not finite.
RotorSpeeds clamp_rotor_speed_command(const RotorParams& rotor, const RotorSpeeds& commanded_radps);

/// True when every command is finite and inside [min_speed_radps, max_speed_radps] (with
/// a relative 1e-9 of slack for an allocator's rounding). A command that is not is no
/// command at all: the controller does not send it and the plant counts it as lost.
bool rotor_command_in_range(const RotorParams& rotor, const RotorSpeeds& commanded_radps);

/// tau for one rotor (0 means "no lag": the speed jumps to the command).
inline double motor_time_constant_s(const RotorParams& rotor, double speed_radps, double commanded_radps) {
  return commanded_radps > speed_radps ? rotor.time_constant_up_s : rotor.time_constant_down_s;
}

/// Exact lag solution for one rotor after `elapsed_s` with the command held.
inline double lagged_rotor_speed_radps(double speed_radps, double commanded_radps, double time_constant_s,
                                       double elapsed_s) {
  if (time_constant_s <= 0.0) return commanded_radps;
  return commanded_radps + (speed_radps - commanded_radps) * std::exp(-elapsed_s / time_constant_s);
}

/// Rotor speeds at the three RK4 nodes of one step of length h: t0, t0 + h/2, t0 + h.
struct RotorSpeedNodes {
  RotorSpeeds start_radps{};
  RotorSpeeds mid_radps{};
  RotorSpeeds end_radps{};
};

inline RotorSpeedNodes rotor_speed_nodes(const RotorParams& rotor, const RotorSpeeds& speed_radps,
                                         const RotorSpeeds& commanded_radps, double step_s) {
  RotorSpeedNodes nodes;
  nodes.start_radps = speed_radps;
  for (std::size_t i = 0; i < 4; ++i) {
    const double tau = motor_time_constant_s(rotor, speed_radps[i], commanded_radps[i]);
    if (tau <= 0.0) {
      // No lag: the speed jumps to the command at t0+, so all three nodes see it.
      nodes.start_radps[i] = commanded_radps[i];
      nodes.mid_radps[i] = commanded_radps[i];
      nodes.end_radps[i] = commanded_radps[i];
      continue;
    }
    const double decay_half = std::exp(-0.5 * step_s / tau);  // one exp per rotor per step
    const double offset = speed_radps[i] - commanded_radps[i];
    nodes.mid_radps[i] = commanded_radps[i] + offset * decay_half;
    nodes.end_radps[i] = commanded_radps[i] + offset * decay_half * decay_half;
  }
  return nodes;
}

}  // namespace tf::dynamics
