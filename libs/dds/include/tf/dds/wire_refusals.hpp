#pragma once
// Samples that Cyclone refused on receipt, before any reader of ours saw them:
//   oversize   larger than the domain's MaxSampleSize (ParticipantOptions::
//              max_sample_size_bytes): dropped from the first fragment's header, so no
//              reassembly buffer was ever allocated for it;
//   malformed  not a valid serialisation of the topic's type: a string longer than its
//              bound or without its terminating NUL, an enum value outside the enum, a
//              sequence longer than the payload, a truncated payload.
// Cyclone reports each such sample once, as a warning in its log, naming the topic and
// the type. install() routes Cyclone's log through a counter per table topic and reason
// (every other message still goes to stderr as before); counts are process-wide.
#include <cstdint>
#include <string_view>

namespace tf::dds::wire_refusals {

struct Counts {
  std::uint64_t oversize = 0;
  std::uint64_t malformed = 0;
  std::uint64_t total() const { return oversize + malformed; }
};

/// Installs the counting log sink (idempotent, thread-safe). The first three refusals,
/// then every 1000th, are written to stderr; the rest are only counted (a flood of them
/// must not become a flood of log lines).
void install();

/// Refusals on the table topic with this DDS name ("trustfly/learner/esn_weights"), and
/// on every topic (including ones not in the table).
Counts on_topic(std::string_view topic_name);
Counts all();

/// "oversize sample on trustfly/learner/esn_weights"-style fixed text of the latest
/// refusal, "" before the first. Never allocates.
const char* last();

/// Feeds one Cyclone log message (as the sink receives it) to the counters; returns
/// whether it was a refusal. For tests and the fuzz target.
bool count_message(std::string_view message);

}  // namespace tf::dds::wire_refusals
