#pragma once
// What `trustfly replay` will publish: each selected channel of the file mapped to its
// topic-table row, with the QoS recorded in the channel's metadata. No DDS here.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tf/dds/topic_table.hpp"
#include "tf/mcap/reader.hpp"

namespace tf::cli {

struct ReplayChannel {
  std::uint16_t channel_id = 0;
  std::string topic;
  dds::TopicSpec spec{};           ///< the table row with the recorded QoS
  std::uint64_t messages_in_file = 0;
};

struct ReplayPlan {
  std::vector<ReplayChannel> channels;   ///< selected, in channel-id order
  std::vector<std::string> filtered_out; ///< topics of channels that --topics left out
  std::uint64_t log_start_ns = 0;        ///< first and last log time in the file
  std::uint64_t log_end_ns = 0;
  std::uint64_t message_count = 0;

  /// The selected channel with this id, or nullptr.
  const ReplayChannel* find(std::uint16_t channel_id) const;
};

/// Maps every channel whose topic matches `topics_regex` (ECMAScript, whole name; empty:
/// all). Throws std::invalid_argument, naming the file and the channel, for a selected
/// channel that is not a trustfly topic, whose type or message encoding differs from the
/// table's, or whose QoS metadata is malformed; and when nothing is selected.
ReplayPlan plan_replay(const mcap::Summary& summary, const std::string& file, const std::string& topics_regex);

/// `--vehicle N[,M]`: checks that every wanted vehicle has samples on the plan's
/// channels other than the heartbeat (which the fleet-wide logger sends as vehicle 0);
/// throws std::invalid_argument naming the file, the vehicle and the vehicles it has.
void check_vehicles_present(const mcap::Reader& reader, const ReplayPlan& plan, const std::string& file,
                            const std::vector<std::uint32_t>& wanted);

}  // namespace tf::cli
