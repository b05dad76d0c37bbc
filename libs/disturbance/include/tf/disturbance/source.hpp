#pragma once
// One small interface for every disturbance source (wind, gusts, turbulence, lumped
// forces and torques). A source reports what it does to the vehicle during one control
// period; the DisturbanceSet adds the sources up into a tf::dynamics::DisturbanceInput.
//
// Frames and units follow docs/conventions.md: forces in NED (the thesis' lumped f_a
// of 2.1 is inertial), torques in the body frame FRD (tau_a), air velocity in NED.
#include <cstdint>

#include <Eigen/Core>

#include "tf/dynamics/types.hpp"

namespace tf::disturbance {

/// What one source contributes. A source acting "through drag" fills only
/// wind_velocity_ned_mps (the plant computes the drag from the air-relative velocity);
/// a source given as a lumped wrench fills force/torque.
struct SourceOutput {
  Eigen::Vector3d force_ned_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_body_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d wind_velocity_ned_mps = Eigen::Vector3d::Zero();
};

class DisturbanceSource {
 public:
  virtual ~DisturbanceSource() = default;

  /// Output at sim time `time_s` for the true vehicle state. Const: calling it twice
  /// gives the same answer; stateful sources only change in advance().
  [[nodiscard]] virtual SourceOutput evaluate(double time_s,
                                              const dynamics::RigidBodyState& state) const = 0;

  /// Moves internal state (if any) forward by dt_s > 0. `state` is the true state at
  /// the start of the interval (turbulence filters depend on airspeed and altitude).
  virtual void advance(double /*dt_s*/, const dynamics::RigidBodyState& /*state*/) {}

  /// Restarts the random stream of a stochastic source; no-op for deterministic ones.
  virtual void reseed(std::uint64_t /*seed*/) {}

 protected:
  DisturbanceSource() = default;
  DisturbanceSource(const DisturbanceSource&) = default;
  DisturbanceSource& operator=(const DisturbanceSource&) = default;
  DisturbanceSource(DisturbanceSource&&) = default;
  DisturbanceSource& operator=(DisturbanceSource&&) = default;
};

}  // namespace tf::disturbance
