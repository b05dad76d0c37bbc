#include "tf/dds/qos_metadata.hpp"

#include <charconv>
#include <limits>
#include <stdexcept>

namespace tf::dds {
namespace {

const char* reliability_text(Reliability r) { return r == Reliability::kReliable ? "reliable" : "best_effort"; }
const char* durability_text(Durability d) { return d == Durability::kTransientLocal ? "transient_local" : "volatile"; }
const char* order_text(DestinationOrder o) {
  return o == DestinationOrder::kBySourceTimestamp ? "by_source_timestamp" : "by_reception_timestamp";
}

[[noreturn]] void bad(const std::string& where, const std::string& key, const std::string& value,
                      const std::string& expected) {
  throw std::invalid_argument(where + ": metadata key '" + key + "' is '" + value + "'; expected " + expected);
}

/// A non-negative decimal integer no larger than `max`.
std::int64_t parse_count(const std::string& where, const std::string& key, const std::string& value, std::int64_t max) {
  std::int64_t v = -1;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc{} || end != value.data() + value.size() || v < 0 || v > max)
    bad(where, key, value, "an integer in 0 .. " + std::to_string(max));
  return v;
}

}  // namespace

QosMetadata qos_metadata(const TopicSpec& spec) {
  QosMetadata m;
  m["topic_id"] = std::string(spec.id);
  m["type"] = std::string(spec.type_name);
  m["reliability"] = reliability_text(spec.reliability);
  m["durability"] = durability_text(spec.durability);
  m["history"] = spec.history_depth == 0 ? "keep_all" : "keep_last";
  m["history_depth"] = std::to_string(spec.history_depth);
  m["deadline_ns"] = std::to_string(spec.deadline.count());
  m["liveliness_lease_ns"] = std::to_string(spec.liveliness_lease.count());
  m["destination_order"] = order_text(spec.destination_order);
  return m;
}

TopicSpec spec_from_qos_metadata(const TopicSpec& table_row, const QosMetadata& metadata, const std::string& where) {
  TopicSpec spec = table_row;
  auto value = [&](const char* key) -> const std::string* {
    const auto it = metadata.find(key);
    return it == metadata.end() ? nullptr : &it->second;
  };
  if (const auto* v = value("type"); v && *v != table_row.type_name)
    bad(where, "type", *v, "'" + std::string(table_row.type_name) + "', the type of topic '" +
                               std::string(table_row.name) + "' in the topic table");
  if (const auto* v = value("reliability")) {
    if (*v == "reliable") spec.reliability = Reliability::kReliable;
    else if (*v == "best_effort") spec.reliability = Reliability::kBestEffort;
    else bad(where, "reliability", *v, "reliable or best_effort");
  }
  if (const auto* v = value("durability")) {
    if (*v == "volatile") spec.durability = Durability::kVolatile;
    else if (*v == "transient_local") spec.durability = Durability::kTransientLocal;
    else bad(where, "durability", *v, "volatile or transient_local");
  }
  const std::string* history = value("history");
  if (history && *history != "keep_last" && *history != "keep_all")
    bad(where, "history", *history, "keep_last or keep_all");
  if (const auto* v = value("history_depth"))
    spec.history_depth = static_cast<std::int32_t>(
        parse_count(where, "history_depth", *v, std::numeric_limits<std::int32_t>::max()));
  if (history && *history == "keep_all") spec.history_depth = 0;
  if (history && *history == "keep_last" && spec.history_depth == 0)
    bad(where, "history_depth", "0", "at least 1 with history keep_last");
  constexpr std::int64_t kMaxNs = std::numeric_limits<std::int64_t>::max();
  if (const auto* v = value("deadline_ns")) spec.deadline = std::chrono::nanoseconds(parse_count(where, "deadline_ns", *v, kMaxNs));
  if (const auto* v = value("liveliness_lease_ns"))
    spec.liveliness_lease = std::chrono::nanoseconds(parse_count(where, "liveliness_lease_ns", *v, kMaxNs));
  if (const auto* v = value("destination_order")) {
    if (*v == "by_source_timestamp") spec.destination_order = DestinationOrder::kBySourceTimestamp;
    else if (*v == "by_reception_timestamp") spec.destination_order = DestinationOrder::kByReceptionTimestamp;
    else bad(where, "destination_order", *v, "by_source_timestamp or by_reception_timestamp");
  }
  return spec;
}

}  // namespace tf::dds
