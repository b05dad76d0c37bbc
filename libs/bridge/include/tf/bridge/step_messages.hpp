#pragma once
// The IDL samples the controller side publishes, built from the lockstep roles, in one
// place so that the controller service and `trustfly sim --out` write the same fields.
// (State, command, wrench and reference go through to_message in messages.hpp.)
#include <cstdint>
#include <vector>

#include "tf/bridge/messages.hpp"
#include "tf/bridge/snapshot.hpp"
#include "tf/bridge/stamp.hpp"
#include "tf/sim/external_reference.hpp"
#include "tf/sim/roles.hpp"
#include "trustfly.h"

namespace tf::bridge {

/// trustfly/controller/status for the command just computed by `role` (the same fields
/// as the controller service's status): the law's
/// errors and estimates, the allocation's saturation, and with a learning controller
/// the snapshot counters (5.10-5.12). Latency and deadline fields stay zero (the
/// caller fills them if it measures them).
trustfly_ControllerStatus controller_status_message(const Stamp& stamp, const sim::ControllerRole& role,
                                                    const ActuatorCommand& command, bool external_reference);

/// The setpoint counters of the controller's reference envelope into its status.
void fill_setpoint_status(trustfly_ControllerStatus& status, const sim::SetpointCounters& counters,
                          bool reference_failsafe);

/// trustfly/learner/esn_weights for the learner's current readout (W_out of (5.3),
/// 6 x feature_count row-major). `weights` receives the values the message points into
/// and must outlive it. train_time_s is left 0: a wall time would make logs of the same
/// run differ.
trustfly_EsnWeightSnapshot esn_snapshot_message(const Stamp& stamp, const esn::Learner& learner,
                                                std::vector<double>& weights);

/// trustfly/learner/residual after the learner consumed the sample of `step` (as the
/// learner service publishes it): the prediction y[step] (5.12) and the label (5.5) of
/// step - 1, which the sample of `step` completes; snapshot_version = the newest readout.
using ResidualOfStep = ResidualReport;
trustfly_ResidualEstimate residual_message(const Stamp& stamp, const ResidualOfStep& residual);

}  // namespace tf::bridge
