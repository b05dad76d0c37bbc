#pragma once
// ReferenceSetpoint <-> trajectory::ReferencePoint (exact copies).
#include "tf/bridge/stamp.hpp"
#include "tf/trajectory/reference_point.hpp"
#include "trustfly.h"

namespace tf::bridge {

trustfly_ReferenceSetpoint to_message(const Stamp& stamp, const trajectory::ReferencePoint& reference);
/// Throws std::invalid_argument if the mode is neither position nor attitude.
trajectory::ReferencePoint reference_point(const trustfly_ReferenceSetpoint& m);

}  // namespace tf::bridge
