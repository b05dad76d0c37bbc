#pragma once
// Rigid-body equations of motion, thesis (2.1), in NED/FRD:
//   p' = v
//   m v' = m g e3 + F          (F: every non-gravitational force in NED, here R f_u + drag + f_a)
//   R' = R hat(w)
//   J w' = -hat(w) J w + tau   (tau: every torque in the body frame, here tau_u + drag + tau_a)
// Pure functions on fixed-size Eigen types: no allocation, no state.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()
#include <Eigen/LU>        // inverse()

#include "tf/dynamics/types.hpp"

namespace tf::dynamics {

/// Mass and inertia as used by the integrator; the inverse is cached because w' needs it
/// at every stage. Build with from() so the two never disagree.
struct MassProperties {
  double mass_kg = 1.0;
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d inertia_inverse_per_kgm2 = Eigen::Matrix3d::Identity();

  static MassProperties from(double mass_kg, const Eigen::Matrix3d& inertia_kgm2) {
    MassProperties out;
    out.mass_kg = mass_kg;
    out.inertia_kgm2 = inertia_kgm2;
    out.inertia_inverse_per_kgm2 = inertia_kgm2.inverse();
    return out;
  }
};

/// Time derivative of RigidBodyState. The attitude part is the body angular velocity w
/// in R' = R hat(w) (a tangent vector, not a matrix).
struct StateDerivative {
  Eigen::Vector3d position_rate_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_ned_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_rate_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration_body_radps2 = Eigen::Vector3d::Zero();
};

/// Non-gravitational wrench on the body: force in NED, torque in the body frame.
struct BodyWrench {
  Eigen::Vector3d force_ned_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_body_Nm = Eigen::Vector3d::Zero();
};

/// (2.1) for a given wrench.
inline StateDerivative rigid_body_derivative(const RigidBodyState& x, const MassProperties& mass,
                                             double gravity_mps2, const BodyWrench& wrench) {
  StateDerivative d;
  d.position_rate_ned_mps = x.velocity_ned_mps;
  d.acceleration_ned_mps2 = wrench.force_ned_N / mass.mass_kg;
  d.acceleration_ned_mps2.z() += gravity_mps2;
  d.attitude_rate_body_radps = x.angular_velocity_body_radps;
  const Eigen::Vector3d& w = x.angular_velocity_body_radps;
  const Eigen::Vector3d gyroscopic = -w.cross(mass.inertia_kgm2 * w);
  d.angular_acceleration_body_radps2 = mass.inertia_inverse_per_kgm2 * (gyroscopic + wrench.torque_body_Nm);
  return d;
}

}  // namespace tf::dynamics
