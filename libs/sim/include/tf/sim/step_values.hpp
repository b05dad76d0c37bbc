#pragma once
// What the roles of one step hand each other, as library values: the plant's state
// extras, the controller's command and the disturbance's wrench. libs/bridge maps them to
// and from the IDL messages (exact copies), so the simulation core does not depend on the
// wire format.
#include <cstdint>
#include <string>
#include <vector>

#include "tf/disturbance/ground_effect.hpp"
#include "tf/dynamics/types.hpp"

namespace tf::sim {

/// How the controller flew a step (the IDL's ControlMode has the same members in the
/// same order; libs/bridge maps them by name, not by value).
enum class ControlMode : std::uint8_t {
  kPosition,         ///< full position + attitude tracking
  kAttitude,         ///< attitude only (position loop off), e.g. the flip
  kOpenLoop,         ///< fixed rotor commands (controller: none)
  kFailsafeLevel,    ///< lost input: level attitude, hover thrust
  kFailsafeDescent,  ///< failsafe continued: slow descent
};

/// The plant's state beside the rigid body (what trustfly/state/* carries besides it).
struct VehicleStateExtras {
  Eigen::Vector3d acceleration_ned_mps2 = Eigen::Vector3d::Zero();
  dynamics::RotorSpeeds rotor_speed_radps{};
  double mass_kg = 0.0;
  bool on_ground = false;
};

struct ActuatorCommand {
  dynamics::ThrustTorque thrust_torque;
  dynamics::RotorSpeeds rotor_speed_cmd_radps{};
  ControlMode mode = ControlMode::kPosition;
  std::string controller_id;
};

/// One disturbance source's share of the total.
struct WrenchComponent {
  std::string source;
  Eigen::Vector3d force_ned_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_body_Nm = Eigen::Vector3d::Zero();
};

struct DisturbanceWrench {
  dynamics::DisturbanceInput total;
  disturbance::GroundEffectModel ground_effect_model = disturbance::GroundEffectModel::kNone;
  std::vector<WrenchComponent> components;
};

}  // namespace tf::sim
