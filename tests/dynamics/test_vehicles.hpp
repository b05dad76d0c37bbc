#pragma once
// Vehicles for tests that need a model with a closed-form solution.
#include <Eigen/Core>

#include "tf/dynamics/presets.hpp"
#include "tf/dynamics/types.hpp"
#include "tf/dynamics/vehicle_params.hpp"

namespace tf::dynamics::test {

/// AirSim quad geometry with drag and motor lag off: the plant reduces to (2.1) + (2.4).
inline VehicleParams bare_vehicle() {
  VehicleParams v = presets::airsim_quad();
  v.rotor.time_constant_up_s = 0.0;
  v.rotor.time_constant_down_s = 0.0;
  v.drag = DragParams{};
  return v;
}

/// A state at rest at altitude `altitude_m` (z = -altitude_m), level.
inline RigidBodyState at_altitude(double altitude_m) {
  RigidBodyState x;
  x.position_ned_m = Eigen::Vector3d(0.0, 0.0, -altitude_m);
  return x;
}

inline double orthonormality_error(const Eigen::Matrix3d& R) {
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
}

}  // namespace tf::dynamics::test
