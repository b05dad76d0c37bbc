#include "wire_limits.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>

#include "tf/bridge/snapshot_cdr.hpp"
#include "tf/dds/wire_refusals.hpp"
#include "tf/dds/xcdr2_guard.hpp"
#include "tf/esn/types.hpp"

namespace tf::controller {

std::uint32_t max_sample_bytes(const sim::ScenarioSpec& spec, const std::string& controller_name, std::uint64_t seed) {
  if (controller_name != "esn" && controller_name != "adaptive+esn") return kMinMaxSampleBytes;
  const auto params = sim::learning_params_for_run(spec.controllers, {seed, spec.control_period_s, true});
  const auto weights = static_cast<std::uint32_t>(params.reservoir.feature_count() * esn::kQuadrotorOutputCount);
  return std::max<std::uint32_t>(kMinMaxSampleBytes, static_cast<std::uint32_t>(bridge::snapshot_cdr_size(weights)));
}

dds::ParticipantOptions participant_options(const service::CommonOptions& common, const sim::ScenarioSpec& spec,
                                            const std::string& controller_name, std::uint64_t seed) {
  dds::wire_refusals::install();
  dds::ParticipantOptions options = service::participant_options(common);
  options.max_sample_size_bytes = max_sample_bytes(spec, controller_name, seed);
  return options;
}

void add_refusals(trustfly_ControllerStatus& status, const SnapshotReceiver* snapshots,
                  const LearnerAdoption* adoption, const ResidualReports* reports) {
  if (reports != nullptr) status.reports_foreign = static_cast<std::uint32_t>(reports->foreign());
  if (snapshots != nullptr) status.snapshots_foreign = static_cast<std::uint32_t>(snapshots->foreign());
  if (adoption != nullptr) status.learner_claims_foreign = static_cast<std::uint32_t>(adoption->foreign_claims());
  status.wire_samples_refused = static_cast<std::uint32_t>(dds::wire_refusals::all().total());
  // Truncated to the field if need be (a reason is never worth failing a step for).
  std::snprintf(status.last_wire_refusal, sizeof status.last_wire_refusal, "%s", dds::wire_refusals::last());
}

void log_refusals(const sim::LearningStatus& learning, const SnapshotReceiver* snapshots,
                  const LearnerAdoption* adoption, const ResidualReports* reports) {
  std::string rejected;
  for (std::size_t d = 1; d < learning.rejected_by_reason.size(); ++d) {
    if (learning.rejected_by_reason[d] == 0) continue;
    rejected += (rejected.empty() ? "" : ", ") + std::string(esn::to_string(static_cast<esn::SnapshotDecision>(d))) +
                " " + std::to_string(learning.rejected_by_reason[d]);
  }
  std::string wire;
  for (const auto& topic : dds::topic_table()) {
    const auto c = dds::wire_refusals::on_topic(topic.name);
    if (c.total() == 0) continue;
    wire += (wire.empty() ? "" : ", ") + std::string(topic.name) + ": oversize " + std::to_string(c.oversize) +
            ", malformed " + std::to_string(c.malformed);
  }
  spdlog::info("refused input: snapshots rejected [{}]; snapshots foreign {}; reports foreign {}; learner claims "
               "foreign {}; refused on the wire {} [{}], of which truncated XCDR2 {}",
               rejected, snapshots != nullptr ? snapshots->foreign() : 0, reports != nullptr ? reports->foreign() : 0,
               adoption != nullptr ? adoption->foreign_claims() : 0, dds::wire_refusals::all().total(), wire,
               dds::xcdr2_guard::refused());
}

}  // namespace tf::controller
