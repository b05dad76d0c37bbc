#include "tf/runlog/channels.hpp"

#include <span>
#include <string>

#include "tf/idl/idl_text.hpp"

namespace tf::runlog {
namespace {
std::string ns_text(std::chrono::nanoseconds d) { return std::to_string(d.count()); }
}  // namespace

mcap::Metadata channel_metadata(const dds::TopicSpec& spec) {
  mcap::Metadata m;
  m["topic_id"] = std::string(spec.id);
  m["type"] = std::string(spec.type_name);
  m["reliability"] = spec.reliability == dds::Reliability::kReliable ? "reliable" : "best_effort";
  m["durability"] = spec.durability == dds::Durability::kTransientLocal ? "transient_local" : "volatile";
  m["history"] = spec.history_depth == 0 ? "keep_all" : "keep_last";
  m["history_depth"] = std::to_string(spec.history_depth);
  m["deadline_ns"] = ns_text(spec.deadline);
  m["liveliness_lease_ns"] = ns_text(spec.liveliness_lease);
  m["publisher"] = std::string(spec.publisher);
  m["rate"] = std::string(spec.rate);
  m["recorded_with"] = "keep_all, no deadline";
  return m;
}

std::uint16_t TopicChannels::channel(const dds::TopicSpec& spec) {
  if (const auto it = channels_.find(spec.id); it != channels_.end()) return it->second;
  auto [schema, inserted] = schemas_.try_emplace(spec.type_name, 0);
  if (inserted) {
    const std::string_view idl = idl::trustfly_idl_text();
    const std::span<const std::byte> idl_bytes(reinterpret_cast<const std::byte*>(idl.data()), idl.size());
    schema->second = writer_.add_schema(std::string(spec.type_name), "omgidl", idl_bytes);
  }
  const std::uint16_t id = writer_.add_channel(schema->second, std::string(spec.name), "cdr", channel_metadata(spec));
  channels_.emplace(spec.id, id);
  return id;
}

}  // namespace tf::runlog
