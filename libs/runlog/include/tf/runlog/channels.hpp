#pragma once
// How trustfly topics become MCAP channels, shared by every writer of trustfly logs (the
// logger recording DDS, `trustfly sim --out` writing an embedded run), so their files
// are the same format: one `omgidl` schema per type named by the scoped IDL type, with the
// complete IDL text as its data; one channel per topic named by the DDS topic name,
// message encoding `cdr`, and metadata with the topic's table QoS and type.
#include <cstdint>
#include <map>
#include <string_view>

#include "tf/dds/topic_table.hpp"
#include "tf/mcap/writer.hpp"

namespace tf::runlog {

/// The channel metadata for a table topic (its QoS and type, and how it was recorded).
mcap::Metadata channel_metadata(const dds::TopicSpec& spec);

/// Registers schemas (once per type) and channels on a writer.
class TopicChannels {
 public:
  explicit TopicChannels(mcap::Writer& writer) : writer_(writer) {}
  /// The channel of this topic, registered on first use.
  std::uint16_t channel(const dds::TopicSpec& spec);
  bool has(const dds::TopicSpec& spec) const { return channels_.count(spec.id) > 0; }

 private:
  mcap::Writer& writer_;
  std::map<std::string_view, std::uint16_t> schemas_;   // type name -> schema id
  std::map<std::string_view, std::uint16_t> channels_;  // topic id -> channel id
};

}  // namespace tf::runlog
