#pragma once
// A table topic's QoS as string key/value pairs, as the logger stores them in each MCAP
// channel's metadata and replay reads them back: a recording says with which QoS its
// topics were published even after the topic table has changed.
//
// Keys: topic_id, type, reliability (reliable | best_effort), durability (volatile |
// transient_local), history (keep_last | keep_all), history_depth, deadline_ns,
// liveliness_lease_ns (0: none / infinite), destination_order (by_source_timestamp |
// by_reception_timestamp).
#include <map>
#include <string>

#include "tf/dds/topic_table.hpp"

namespace tf::dds {

using QosMetadata = std::map<std::string, std::string>;

/// The keys above for one table row.
QosMetadata qos_metadata(const TopicSpec& spec);

/// `table_row` with the QoS that `metadata` records. A key that an older recording lacks
/// keeps the table's value. Throws std::invalid_argument naming the key, the value found
/// and what is accepted; `where` prefixes the message (e.g. "run.mcap: channel 3 'x'").
TopicSpec spec_from_qos_metadata(const TopicSpec& table_row, const QosMetadata& metadata, const std::string& where);

}  // namespace tf::dds
