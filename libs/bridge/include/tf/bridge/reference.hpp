#pragma once
// ReferenceSetpoint <-> trajectory::ReferencePoint (exact copies), and the checks a
// received setpoint gets before the controller decodes it.
#include "tf/bridge/stamp.hpp"
#include "tf/control/reference_envelope.hpp"
#include "tf/sim/external_reference.hpp"
#include "tf/trajectory/reference_point.hpp"
#include "trustfly.h"

namespace tf::bridge {

trustfly_ReferenceSetpoint to_message(const Stamp& stamp, const trajectory::ReferencePoint& reference);
/// Throws std::invalid_argument if the mode is neither position nor attitude.
trajectory::ReferencePoint reference_point(const trustfly_ReferenceSetpoint& m);

/// The checks on the message itself that a decoded ReferencePoint can no longer show:
/// the mode enum, every double finite (stamp, quaternion and thrust included) and, in
/// attitude mode, a unit quaternion (|q| within 1e-3 of 1).
control::SetpointVerdict check_setpoint_message(const trustfly_ReferenceSetpoint& m);

/// What sim::ExternalReference::offer takes: the stamp, check_setpoint_message's
/// verdict and, when it accepts, the decoded reference. Never throws.
sim::ReceivedSetpoint received_setpoint(const trustfly_ReferenceSetpoint& m);

}  // namespace tf::bridge
