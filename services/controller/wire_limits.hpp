#pragma once
// What the controller accepts from the wire, and what it reports about the rest.
#include <cstdint>
#include <string>

#include "learner_adoption.hpp"
#include "residual_reports.hpp"
#include "snapshot_receiver.hpp"
#include "tf/dds/participant.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/sim/learning_controller.hpp"
#include "tf/sim/scenario.hpp"
#include "trustfly.h"

namespace tf::controller {

/// No sample the controller reads is near this size except a large readout's snapshot;
/// discovery data are a few kB.
inline constexpr std::uint32_t kMinMaxSampleBytes = 64 * 1024;

/// The largest serialised sample the controller accepts: its own readout's snapshot
/// (learning controllers), but at least kMinMaxSampleBytes.
std::uint32_t max_sample_bytes(const sim::ScenarioSpec& spec, const std::string& controller_name, std::uint64_t seed);

/// The service's participant options with Cyclone's MaxSampleSize at max_sample_bytes():
/// a larger sample (e.g. a snapshot of 2 million weights) is dropped on receipt, before
/// any buffer is allocated for it, and counted (tf/dds/wire_refusals.hpp, installed here).
dds::ParticipantOptions participant_options(const service::CommonOptions& common, const sim::ScenarioSpec& spec,
                                            const std::string& controller_name, std::uint64_t seed);

/// The status fields about refused input (idl ControllerStatus, last four fields);
/// receiver and adoption may be null (no learner process). Allocation-free.
void add_refusals(trustfly_ControllerStatus& status, const SnapshotReceiver* snapshots,
                  const LearnerAdoption* adoption, const ResidualReports* reports = nullptr);

/// One log line at the end of the run: snapshot rejections per reason, foreign
/// snapshots and learner claims, and the samples refused on the wire per topic. The
/// hostile-participant test reads it.
void log_refusals(const sim::LearningStatus& learning, const SnapshotReceiver* snapshots,
                  const LearnerAdoption* adoption, const ResidualReports* reports = nullptr);

}  // namespace tf::controller
