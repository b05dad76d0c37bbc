#pragma once
// Quadrotor X mixer, thesis (2.4): [T, tau_x, tau_y, tau_z] = M [w1^2, w2^2, w3^2, w4^2].
//
//       [  c_T     c_T     c_T     c_T  ]
//   M = [ -c_T l   c_T l   c_T l  -c_T l]
//       [  c_T l  -c_T l   c_T l  -c_T l]
//       [  c_Q     c_Q    -c_Q    -c_Q  ]
//
// Rotor order (docs/conventions.md, "Rotors"): 1 front-right, 2 rear-left, 3 front-left,
// 4 rear-right; rotors 1 and 2 spin counter-clockwise seen from above, 3 and 4 clockwise.
// Speeds are in rad/s here (the thesis writes n in rev/s; c_T, c_Q absorb the factor).
// The rows of M are mutually orthogonal, so M^-1 = M^T diag(1/(4c_T^2), 1/(4c_T^2 l^2),
// 1/(4c_T^2 l^2), 1/(4c_Q^2)) exactly; no numerical inversion is needed.
#include <Eigen/Core>
#include <array>

#include "tf/dynamics/types.hpp"
#include "tf/dynamics/vehicle_params.hpp"

namespace tf::dynamics {

/// Squared rotor speeds, (rad/s)^2, in mixer order. Entries of an inverse-mixer result
/// may be negative (an infeasible wrench); they are never square-rooted unchecked.
using RotorSpeedsSquared = std::array<double, 4>;

/// Signs of the torque rows of M per rotor (column), from the rotor positions and spins.
inline constexpr std::array<double, 4> kRollSign = {-1.0, 1.0, 1.0, -1.0};
inline constexpr std::array<double, 4> kPitchSign = {1.0, -1.0, 1.0, -1.0};
inline constexpr std::array<double, 4> kYawSign = {1.0, 1.0, -1.0, -1.0};

class Mixer {
 public:
  /// Throws std::invalid_argument unless all three are finite and > 0.
  Mixer(double thrust_coefficient_N_per_radps2, double torque_coefficient_Nm_per_radps2, double moment_arm_m);
  explicit Mixer(const VehicleParams& vehicle)
      : Mixer(vehicle.rotor.thrust_coefficient_N_per_radps2, vehicle.rotor.torque_coefficient_Nm_per_radps2,
              vehicle.moment_arm_m) {}

  /// Forward mixer (2.4) from squared speeds.
  ThrustTorque thrust_torque_from_squared(const RotorSpeedsSquared& w2) const {
    ThrustTorque out;
    out.thrust_N = c_T_ * (w2[0] + w2[1] + w2[2] + w2[3]);
    out.torque_body_Nm.x() = c_T_l_ * (-w2[0] + w2[1] + w2[2] - w2[3]);
    out.torque_body_Nm.y() = c_T_l_ * (w2[0] - w2[1] + w2[2] - w2[3]);
    out.torque_body_Nm.z() = c_Q_ * (w2[0] + w2[1] - w2[2] - w2[3]);
    return out;
  }

  /// Forward mixer (2.4) from rotor speeds, rad/s.
  ThrustTorque thrust_torque(const RotorSpeeds& speeds_radps) const {
    RotorSpeedsSquared w2;
    for (std::size_t i = 0; i < 4; ++i) w2[i] = speeds_radps[i] * speeds_radps[i];
    return thrust_torque_from_squared(w2);
  }

  /// Exact inverse M^-1 [T, tau]; entries may be negative if the wrench is infeasible.
  RotorSpeedsSquared speeds_squared(const ThrustTorque& wrench) const;

  /// Rotor speeds for a wrench: sqrt(max(s_i, 0)) clamped to [min, max] rad/s. No
  /// desaturation priority: if a limit is hit the realised wrench differs.
  RotorSpeeds rotor_speeds(const ThrustTorque& wrench, double min_speed_radps, double max_speed_radps) const;

  Eigen::Matrix4d matrix() const;
  Eigen::Matrix4d inverse_matrix() const;

  double thrust_coefficient_N_per_radps2() const { return c_T_; }
  double torque_coefficient_Nm_per_radps2() const { return c_Q_; }
  double moment_arm_m() const { return l_; }

 private:
  double c_T_;
  double c_Q_;
  double l_;
  double c_T_l_;
};

/// Equal rotor speeds whose thrust balances m g exactly (no drag, no ground effect).
RotorSpeeds hover_rotor_speeds(const VehicleParams& vehicle, double mass_kg);

}  // namespace tf::dynamics
