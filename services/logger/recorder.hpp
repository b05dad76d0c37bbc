#pragma once
// The logger's core: one raw-CDR reader per selected topic (keep-all, reliable as the
// table says, no deadline), one waitset over all of them, and an MCAP writer that stores
// each sample's bytes as they arrived. Schema: the scoped IDL type with the complete IDL
// text (`omgidl`); message encoding `cdr`; log time = receive time (CLOCK_REALTIME),
// publish time = the writer's source timestamp. Channel metadata records the topic's
// table QoS and type, so replay can republish with the same QoS.
//
// Loss it can see is reported: sequence gaps in the `step` stamp per writer on the
// per-step topics, and DDS's sample-lost status.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tf/dds/cdr_peek.hpp"
#include "tf/dds/raw.hpp"
#include "tf/dds/waitset.hpp"
#include "tf/mcap/writer.hpp"

namespace tf::logger {

struct RecorderOptions {
  std::filesystem::path out;
  std::uint64_t chunk_size_bytes = 1u << 20;
  /// The open chunk is written at least this often, so a crash loses at most this much.
  double flush_interval_s = 1.0;
  std::vector<const dds::TopicSpec*> topics;
  /// Called for every heartbeat sample recorded (e.g. to stop when the plant finishes).
  std::function<void(const dds::HeartbeatPeek&)> on_heartbeat;
  /// Lockstep run: its per-step streams are transient-local (service::lockstep_qos), so
  /// the logger requests their first steps too and the file starts at step 0 however
  /// late it matches. Off (real time, or unknown): volatile readers, which match any writer.
  bool lockstep = false;
  /// MCAP Metadata records written at the start (e.g. "trustfly_run": the scenario).
  std::vector<std::pair<std::string, mcap::Metadata>> metadata;
  void validate() const;
};

struct TopicCounters {
  std::uint64_t samples = 0;
  std::uint64_t bytes = 0;
  std::uint64_t gaps = 0;           ///< jumps in `step` from one writer
  std::uint64_t missing_steps = 0;  ///< steps skipped over by those jumps
  std::uint64_t lost_by_dds = 0;    ///< sample-lost status (total_count)
  std::uint32_t writers_seen = 0;
  /// Writers whose step tracking was dropped to keep the map bounded (kMaxTrackedWriters):
  /// a gap in one of those after it is heard again cannot be seen.
  std::uint64_t writers_forgotten = 0;
};

/// Per topic, at most this many writers' last steps are kept (each ~64 bytes): a
/// long run with restarting publishers must not grow the logger. The least recently
/// heard writer is forgotten first.
inline constexpr std::size_t kMaxTrackedWriters = 256;

/// Whether a topic carries exactly one sample per plant step, so that a jump in `step`
/// from one writer is a lost sample.
bool is_per_step_topic(const dds::TopicSpec& spec);

class Recorder {
 public:
  Recorder(const dds::Participant& participant, RecorderOptions options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Waits up to `timeout` for data, then records everything available. Returns the
  /// number of samples recorded.
  std::size_t poll(std::chrono::nanoseconds timeout);
  /// Records what is left and finalises the file.
  void finish();

  struct Topic;
  std::vector<std::pair<const dds::TopicSpec*, TopicCounters>> counters() const;
  std::uint64_t total_samples() const noexcept { return total_samples_; }
  const mcap::Writer& writer() const noexcept { return writer_; }

 private:
  std::size_t drain(Topic& topic);
  void track_step(Topic& topic, dds_instance_handle_t writer, std::uint64_t step);
  RecorderOptions options_;
  const dds::Participant& participant_;
  mcap::Writer writer_;
  std::vector<std::unique_ptr<Topic>> topics_;
  dds::Waitset waitset_;  // over every topic's reader
  std::uint64_t total_samples_ = 0;
  std::chrono::steady_clock::time_point last_flush_ = std::chrono::steady_clock::now();
  bool finished_ = false;
};

}  // namespace tf::logger
