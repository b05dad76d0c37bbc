// fleet_faults_check RUN.MCAP PARTITION_START_NS PARTITION_END_NS: what a fleet's
// recording says about each vehicle's learner link, as one JSON object keyed by vehicle
// id, for fleet_faults_test.sh. From trustfly/controller/status (every step of every
// vehicle): the steps flown on the base law alone (snapshot_version_applied 0 once a
// learner's weights had been in use), those inside the partition's wall-clock window
// (source_wall_time_ns), the fallbacks (compensating -> not), the first step after the
// partition whose weights are newer than any before it (re-adoption), the readout
// versions never applied, the rejections, and |e_p| over the run; from
// trustfly/learner/esn_weights the snapshots the recorder got and the versions missing.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tf/bridge/snapshot.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/mcap/reader.hpp"

namespace {

struct StatusRow {
  std::int64_t wall_ns = 0;
  std::uint64_t version = 0;  // readout version in use, 0: the base law alone
  double position_error_m = 0.0;
  std::uint32_t snapshots_rejected = 0;
  std::uint32_t deadline_misses = 0;
  std::string last_reject_reason;
};

struct Vehicle {
  std::map<std::uint64_t, StatusRow> status;  // by step
  std::set<std::uint64_t> recorded_versions;
  std::uint64_t recorded_snapshots = 0;
};

nlohmann::json summarize(const Vehicle& v, std::int64_t start_ns, std::int64_t end_ns) {
  std::uint64_t in_partition = 0, fallback_in_partition = 0, fallbacks = 0, base_law_steps = 0;
  std::uint64_t version_before = 0, max_version = 0;
  std::set<std::uint64_t> applied;
  bool adopted = false, compensating = false, finite = true;
  nlohmann::json readopted = nullptr;
  double sum_sq = 0.0, max_error = 0.0;
  for (const auto& [step, r] : v.status) {
    finite = finite && std::isfinite(r.position_error_m);
    sum_sq += r.position_error_m * r.position_error_m;
    max_error = std::max(max_error, r.position_error_m);
    if (r.version > 0) {
      applied.insert(r.version);
      max_version = std::max(max_version, r.version);
      if (r.wall_ns < start_ns) version_before = std::max(version_before, r.version);
      if (readopted.is_null() && r.wall_ns > end_ns && r.version > version_before)
        readopted = {{"step", step}, {"version", r.version}, {"after_partition_s", 1e-9 * double(r.wall_ns - end_ns)}};
      adopted = compensating = true;
    } else if (adopted) {
      ++base_law_steps;
      if (compensating) ++fallbacks;
      compensating = false;
    }
    if (r.wall_ns >= start_ns && r.wall_ns <= end_ns) {
      ++in_partition;
      if (r.version == 0) ++fallback_in_partition;
    }
  }
  const StatusRow last = v.status.empty() ? StatusRow{} : v.status.rbegin()->second;
  const std::uint64_t recorded_max = v.recorded_versions.empty() ? 0 : *v.recorded_versions.rbegin();
  return {{"status_samples", v.status.size()},
          {"last_step", v.status.empty() ? 0 : v.status.rbegin()->first},
          {"steps_in_partition", in_partition},
          {"base_law_steps_in_partition", fallback_in_partition},
          {"base_law_steps", base_law_steps},
          {"fallbacks", fallbacks},
          {"version_before_partition", version_before},
          {"readopted", readopted},
          {"max_version_applied", max_version},
          {"versions_applied", applied.size()},
          {"versions_never_applied", max_version - applied.size()},
          {"snapshots_rejected", last.snapshots_rejected},
          {"last_reject_reason", last.last_reject_reason},
          {"deadline_misses", last.deadline_misses},
          {"recorded_snapshots", v.recorded_snapshots},
          {"recorded_versions_missing", recorded_max - v.recorded_versions.size()},
          {"position_error_finite", finite},
          {"position_error_rms_m", v.status.empty() ? 0.0 : std::sqrt(sum_sq / double(v.status.size()))},
          {"position_error_max_m", max_error}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: fleet_faults_check RUN.MCAP PARTITION_START_NS PARTITION_END_NS\n");
    return 2;
  }
  try {
    const std::int64_t start_ns = std::stoll(argv[2]), end_ns = std::stoll(argv[3]);
    std::map<std::uint32_t, Vehicle> vehicles;
    tf::mcap::Reader(argv[1]).for_each_message([&](const tf::mcap::Channel& c, const tf::mcap::MessageView& m) {
      if (c.topic == "trustfly/controller/status") {
        const auto s = tf::dds::decode<trustfly_ControllerStatus>(m.data);
        StatusRow& r = vehicles[s->vehicle_id].status[s->step];
        r.wall_ns = s->source_wall_time_ns;
        r.version = s->snapshot_version_applied;
        r.position_error_m = std::hypot(s->position_error_ned_m[0], s->position_error_ned_m[1], s->position_error_ned_m[2]);
        r.snapshots_rejected = s->snapshots_rejected;
        r.deadline_misses = s->deadline_misses;
        r.last_reject_reason = s->last_reject_reason;
      } else if (c.topic == "trustfly/learner/esn_weights") {
        const auto s = tf::dds::decode<trustfly_EsnWeightSnapshot>(m.data);
        Vehicle& v = vehicles[s->vehicle_id];
        ++v.recorded_snapshots;
        v.recorded_versions.insert(tf::bridge::snapshot_view(s.get()).version);
      }
    });
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [id, v] : vehicles) out[std::to_string(id)] = summarize(v, start_ns, end_ns);
    std::printf("%s\n", out.dump(1).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fleet_faults_check: %s: %s\n", argv[1], e.what());
    return 1;
  }
  return 0;
}
