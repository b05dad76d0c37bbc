#pragma once
// The controller side's messages now live with every other conversion in libs/bridge
// (tf/bridge/step_messages.hpp); these names keep the services' calls unchanged.
#include "tf/bridge/step_messages.hpp"

namespace tf::service {

using bridge::controller_status_message;
using bridge::esn_snapshot_message;
using bridge::fill_setpoint_status;
using bridge::residual_message;
using bridge::ResidualOfStep;

}  // namespace tf::service
