#pragma once
// What one client has yet to be sent. Every subscription has its own bounded ring: when a
// client reads slower than samples arrive, the oldest sample of that channel is dropped
// and counted, so one slow client costs bounded memory, a busy channel cannot crowd out a
// quiet one, and the producer (the DDS thread) never waits. Messages leave in the order
// they were queued. Control messages (advertise, status) have their own bounded list;
// overflowing it means the client has stopped reading entirely (see push_control).
// Not thread-safe: the server guards it.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace tf::foxglove_ws {

/// A payload shared by every client it goes to (one copy per sample).
using SharedPayload = std::shared_ptr<const std::vector<std::byte>>;

struct DataMessage {
  std::uint32_t channel_id = 0;
  std::uint32_t subscription_id = 0;
  std::uint64_t timestamp_ns = 0;
  SharedPayload payload;
};

/// One message to send: text (JSON) or Message Data.
using Outbound = std::variant<std::string, DataMessage>;

class OutboundQueue {
 public:
  OutboundQueue(std::size_t per_channel_limit, std::size_t control_limit);

  /// Queues a sample of a subscribed channel; returns false when it dropped the channel's
  /// oldest queued sample to make room.
  bool push_data(DataMessage message);
  /// Queues a control message; returns false (and queues nothing) when control_limit are
  /// already waiting: the client is not reading at all and should be disconnected.
  bool push_control(std::string json);
  /// The next message in queueing order (control messages first), or nothing.
  std::optional<Outbound> pop();
  bool empty() const noexcept { return control_.empty() && queued_data_ == 0; }

  /// Forgets a channel's queued samples (on unsubscribe or unadvertise).
  void forget_channel(std::uint32_t channel_id);

  /// Samples dropped per channel since the last call (then reset), and in total.
  std::map<std::uint32_t, std::uint64_t> take_new_drops();
  std::uint64_t total_dropped() const noexcept { return total_dropped_; }
  std::size_t queued_data() const noexcept { return queued_data_; }

 private:
  struct Entry {
    std::uint64_t order;
    DataMessage message;
  };
  std::size_t per_channel_limit_;
  std::size_t control_limit_;
  std::uint64_t next_order_ = 0;
  std::map<std::uint32_t, std::deque<Entry>> channels_;
  std::deque<std::string> control_;
  std::size_t queued_data_ = 0;
  std::map<std::uint32_t, std::uint64_t> new_drops_;
  std::uint64_t total_dropped_ = 0;
};

}  // namespace tf::foxglove_ws
