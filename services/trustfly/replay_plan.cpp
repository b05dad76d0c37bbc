#include "replay_plan.hpp"

#include <algorithm>
#include <regex>
#include <set>
#include <stdexcept>

#include "tf/dds/cdr_peek.hpp"
#include "tf/dds/qos_metadata.hpp"

namespace tf::cli {

const ReplayChannel* ReplayPlan::find(std::uint16_t channel_id) const {
  for (const auto& c : channels)
    if (c.channel_id == channel_id) return &c;
  return nullptr;
}

ReplayPlan plan_replay(const mcap::Summary& summary, const std::string& file, const std::string& topics_regex) {
  std::regex filter;
  try {
    filter = std::regex(topics_regex.empty() ? std::string(".*") : topics_regex, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw std::invalid_argument("--topics '" + topics_regex + "' is not a valid regular expression: " + e.what());
  }
  ReplayPlan plan;
  if (summary.statistics) {
    plan.log_start_ns = summary.statistics->message_start_time_ns;
    plan.log_end_ns = summary.statistics->message_end_time_ns;
    plan.message_count = summary.statistics->message_count;
  }
  for (const auto& [id, channel] : summary.channels) {
    if (!std::regex_match(channel.topic, filter)) {
      plan.filtered_out.push_back(channel.topic);
      continue;
    }
    const std::string where = file + ": channel " + std::to_string(id) + " '" + channel.topic + "'";
    const dds::TopicSpec* row = dds::find_topic_by_name(channel.topic);
    if (row == nullptr)
      throw std::invalid_argument(where + " is not a trustfly topic (`trustfly topics` lists them); leave it out with "
                                          "--topics");
    const auto schema = summary.schemas.find(channel.schema_id);
    const std::string schema_name = schema == summary.schemas.end() ? std::string() : schema->second.name;
    if (schema_name != row->type_name)
      throw std::invalid_argument(where + " has schema '" + schema_name + "', but the topic's type is '" +
                                  std::string(row->type_name) + "'");
    if (channel.message_encoding != "cdr")
      throw std::invalid_argument(where + " has message encoding '" + channel.message_encoding +
                                  "'; replay publishes only 'cdr' (raw CDR as the logger records it)");
    ReplayChannel c;
    c.channel_id = id;
    c.topic = channel.topic;
    c.spec = dds::spec_from_qos_metadata(*row, channel.metadata, where);
    if (summary.statistics) {
      const auto& counts = summary.statistics->channel_message_counts;
      const auto it = counts.find(id);
      c.messages_in_file = it == counts.end() ? 0 : it->second;
    }
    plan.channels.push_back(std::move(c));
  }
  if (plan.channels.empty())
    throw std::invalid_argument(file + ": --topics '" + topics_regex + "' selects none of the file's " +
                                std::to_string(summary.channels.size()) + " channels");
  return plan;
}

void check_vehicles_present(const mcap::Reader& reader, const ReplayPlan& plan, const std::string& file,
                            const std::vector<std::uint32_t>& wanted) {
  if (wanted.empty()) return;
  std::set<std::uint16_t> channels;
  for (const auto& c : plan.channels)
    if (c.spec.id != "heartbeat") channels.insert(c.channel_id);
  std::set<std::uint32_t> present;
  reader.for_each_message([&](const mcap::Channel& channel, const mcap::MessageView& m) {
    if (channels.count(channel.id) == 0) return;
    if (const auto stamp = dds::peek_stamp(m.data)) present.insert(stamp->vehicle_id);
  });
  for (const auto id : wanted) {
    if (present.count(id) > 0) continue;
    std::string listed;
    for (const auto p : present) listed += (listed.empty() ? "" : ", ") + std::to_string(p);
    throw std::invalid_argument("--vehicle " + std::to_string(id) + ": " + file +
                                " has no samples of that vehicle on the replayed topics (vehicles in the file: " +
                                (listed.empty() ? std::string("none") : listed) + ")");
  }
}

}  // namespace tf::cli
