#pragma once
// Conversions between idlc-generated message structs and library value types, in one
// place. Every conversion is exact (doubles are copied, never recomputed), which is what
// lets a distributed lockstep run reproduce an embedded run bit for bit.
#include <span>
#include <string>
#include <string_view>

#include "tf/bridge/stamp.hpp"
#include "tf/dynamics/types.hpp"
#include "tf/sim/step_values.hpp"
#include "trustfly.h"

namespace tf::bridge {

// The library values (libs/sim) under the names the services have always used.
using sim::ActuatorCommand;
using sim::DisturbanceWrench;
using sim::VehicleStateExtras;
using sim::WrenchComponent;

// --- enums ---------------------------------------------------------------------------
trustfly_ControlMode to_message(sim::ControlMode mode);
/// Throws std::invalid_argument naming the value if it is not a ControlMode.
sim::ControlMode control_mode(trustfly_ControlMode mode);
trustfly_GroundEffectModel to_message(disturbance::GroundEffectModel model);
/// Throws std::invalid_argument naming the value if it is not a GroundEffectModel.
disturbance::GroundEffectModel ground_effect_model(trustfly_GroundEffectModel model);

// --- vehicle state ---------------------------------------------------------------
trustfly_VehicleState to_message(const Stamp& stamp, const dynamics::RigidBodyState& state,
                                 const VehicleStateExtras& extras);
/// Uses R_ned_from_body_rowmajor (exact), not the quaternion.
dynamics::RigidBodyState rigid_body_state(const trustfly_VehicleState& m);
VehicleStateExtras vehicle_state_extras(const trustfly_VehicleState& m);

// --- actuator command ---------------------------------------------------------------
trustfly_ActuatorCommand to_message(const Stamp& stamp, const ActuatorCommand& command);
/// Throws std::invalid_argument if the mode is not a ControlMode.
ActuatorCommand actuator_command(const trustfly_ActuatorCommand& m);

// --- disturbance wrench ---------------------------------------------------------------
/// The message's component sequence points into `storage`, which must outlive it.
/// At most 8 components travel (the IDL bound); throws std::invalid_argument beyond.
trustfly_DisturbanceWrench to_message(const Stamp& stamp, const DisturbanceWrench& wrench,
                                      std::vector<trustfly_WrenchComponent>& storage);
/// The total only (what the plant integrates), without copying the components: no allocation.
dynamics::DisturbanceInput disturbance_total(const trustfly_DisturbanceWrench& m);
/// Throws std::invalid_argument if the ground-effect model is not a GroundEffectModel.
DisturbanceWrench disturbance_wrench(const trustfly_DisturbanceWrench& m);

// --- received samples ----------------------------------------------------------------
/// Every double a service would use is finite: what it checks before it trusts a sample
/// from the wire (a refused sample is counted by the caller, never propagated).
bool all_finite(const trustfly_VehicleState& m);
bool all_finite(const trustfly_ActuatorCommand& m);
/// The total, thrust ratio and wind (the components are only logged).
bool all_finite(const trustfly_DisturbanceWrench& m);

// --- helpers -------------------------------------------------------------------------
/// Copies into a bounded IDL string; throws std::invalid_argument naming the field if it
/// does not fit.
template <std::size_t N>
void copy_bounded(std::string_view text, char (&out)[N], std::string_view field);

}  // namespace tf::bridge

#include "tf/bridge/messages_inl.hpp"
