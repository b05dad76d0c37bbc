#pragma once
// The DDS side of the viewer: one raw-CDR reader per trustfly topic, drained by one thread
// that hands each sample's bytes, as received, to the WebSocket server. A topic is
// advertised as a channel while it has at least one matched writer, and unadvertised
// when its last writer goes.
//
// Why this never slows the flight: the readers are keep-last (the table's depth), so
// Cyclone acknowledges every sample whether or not we have taken it and no writer waits
// for us; the thread only copies bytes into the clients' bounded queues, which drop
// instead of waiting (tf::foxglove_ws::OutboundQueue).
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include "tf/dds/participant.hpp"
#include "tf/dds/raw.hpp"
#include "tf/dds/waitset.hpp"
#include "tf/foxglove_ws/server.hpp"

namespace tf::viewer {

/// The channel of a table topic: id = row index + 1, `cdr` messages, `omgidl` schema with
/// the complete IDL text (the schema the logger stores in MCAP files).
foxglove_ws::Channel channel_for(const dds::TopicSpec& spec, std::uint32_t id);

struct StreamCounters {
  std::uint64_t samples = 0;  ///< taken from DDS
  std::uint64_t forwarded = 0;  ///< handed to the server while someone subscribed
};

class TopicStreams {
 public:
  TopicStreams(const dds::Participant& participant, foxglove_ws::Server& server);
  ~TopicStreams();
  TopicStreams(const TopicStreams&) = delete;
  TopicStreams& operator=(const TopicStreams&) = delete;

  std::uint64_t samples() const noexcept { return samples_.load(); }
  std::size_t advertised() const noexcept { return advertised_.load(); }

 private:
  struct Stream;
  void run();
  void refresh_advertisements();
  foxglove_ws::Server& server_;
  std::vector<std::unique_ptr<Stream>> streams_;
  dds::Waitset waitset_;  // over every stream's reader, and woken to stop
  std::atomic<bool> running_{true};
  std::atomic<std::uint64_t> samples_{0};
  std::atomic<std::size_t> advertised_{0};
  std::thread thread_;
};

}  // namespace tf::viewer
