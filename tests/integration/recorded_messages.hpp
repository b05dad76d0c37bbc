#pragma once
// The messages of an MCAP recording by topic, in file order, with their times and CDR
// bytes: what the replay tests compare between a recording and its replay.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "tf/mcap/reader.hpp"

namespace tf::testing {

struct Recorded {
  std::uint64_t log_time_ns;
  std::uint64_t publish_time_ns;
  std::vector<std::byte> cdr;
};
using ByTopic = std::map<std::string, std::vector<Recorded>>;

inline ByTopic read_by_topic(const std::filesystem::path& file) {
  ByTopic out;
  mcap::Reader reader(file);
  reader.for_each_message([&](const mcap::Channel& c, const mcap::MessageView& m) {
    out[c.topic].push_back({m.log_time_ns, m.publish_time_ns, {m.data.begin(), m.data.end()}});
  });
  return out;
}

}  // namespace tf::testing
