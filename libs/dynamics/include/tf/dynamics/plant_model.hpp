#pragma once
// The full plant vector field: rotors (2.4) + ground effect + drag + lumped disturbances
// feeding the rigid body (2.1). This is the function the integrator evaluates; it is
// exposed so tests can check it directly.
#include <Eigen/Core>

#include "tf/dynamics/aerodynamics.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/dynamics/rigid_body.hpp"
#include "tf/dynamics/types.hpp"
#include "tf/dynamics/vehicle_params.hpp"

namespace tf::dynamics {

/// Every non-gravitational force (NED) and torque (body) for the given rotor speeds:
///   force  = R ([0, 0, -thrust_ratio * T] + rotor drag + body drag) + f_a
///   torque = tau_u + rotational damping + tau_a
/// Ground effect (App. A) scales the total rotor thrust only (thrust axis), not torques.
inline BodyWrench plant_wrench(const VehicleParams& vehicle, const Mixer& mixer, const RigidBodyState& x,
                               const RotorSpeeds& rotor_speed_radps, const DisturbanceInput& disturbance) {
  const ThrustTorque rotor = mixer.thrust_torque(rotor_speed_radps);
  const Eigen::Matrix3d& R = x.R_ned_from_body;
  const Eigen::Vector3d air_velocity_body_mps =
      R.transpose() * (x.velocity_ned_mps - disturbance.wind_velocity_ned_mps);
  const double speed_sum_radps =
      rotor_speed_radps[0] + rotor_speed_radps[1] + rotor_speed_radps[2] + rotor_speed_radps[3];

  Eigen::Vector3d force_body_N(0.0, 0.0, -disturbance.thrust_ratio * rotor.thrust_N);
  force_body_N += rotor_drag_force_body_N(vehicle.drag.rotor_drag_coefficient_N_per_mps_per_radps,
                                          speed_sum_radps, air_velocity_body_mps);
  force_body_N +=
      body_drag_force_body_N(vehicle.drag.body_drag_coefficients_N_per_mps2, air_velocity_body_mps);

  BodyWrench wrench;
  wrench.force_ned_N = R * force_body_N + disturbance.force_ned_N;
  wrench.torque_body_Nm = rotor.torque_body_Nm +
                          angular_drag_torque_body_Nm(vehicle.drag.angular_drag_coefficient_Nm_per_radps,
                                                      x.angular_velocity_body_radps) +
                          disturbance.torque_body_Nm;
  return wrench;
}

/// Right-hand side of (2.1) with the plant wrench above; `mass` is the current
/// (possibly scheduled) mass and inertia, not necessarily vehicle.mass_kg.
inline StateDerivative plant_derivative(const VehicleParams& vehicle, const Mixer& mixer,
                                        const MassProperties& mass, const RigidBodyState& x,
                                        const RotorSpeeds& rotor_speed_radps,
                                        const DisturbanceInput& disturbance) {
  return rigid_body_derivative(x, mass, vehicle.gravity_mps2,
                               plant_wrench(vehicle, mixer, x, rotor_speed_radps, disturbance));
}

/// What an ideal accelerometer at the centre of mass reads, in the body frame:
/// f = R^T (v' - g e3). Level and at rest it reads [0, 0, -g].
inline Eigen::Vector3d specific_force_body_mps2(const RigidBodyState& x,
                                                const Eigen::Vector3d& acceleration_ned_mps2,
                                                double gravity_mps2) {
  Eigen::Vector3d a = acceleration_ned_mps2;
  a.z() -= gravity_mps2;
  return x.R_ned_from_body.transpose() * a;
}

}  // namespace tf::dynamics
