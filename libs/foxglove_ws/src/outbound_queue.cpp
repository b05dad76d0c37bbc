#include "tf/foxglove_ws/outbound_queue.hpp"

#include <stdexcept>

namespace tf::foxglove_ws {

OutboundQueue::OutboundQueue(std::size_t per_channel_limit, std::size_t control_limit)
    : per_channel_limit_(per_channel_limit), control_limit_(control_limit) {
  if (per_channel_limit == 0) throw std::invalid_argument("OutboundQueue: per_channel_limit must be at least 1");
  if (control_limit == 0) throw std::invalid_argument("OutboundQueue: control_limit must be at least 1");
}

bool OutboundQueue::push_data(DataMessage message) {
  auto& ring = channels_[message.channel_id];
  bool kept_all = true;
  if (ring.size() >= per_channel_limit_) {
    ring.pop_front();
    --queued_data_;
    ++new_drops_[message.channel_id];
    ++total_dropped_;
    kept_all = false;
  }
  ring.push_back(Entry{next_order_++, std::move(message)});
  ++queued_data_;
  return kept_all;
}

bool OutboundQueue::push_control(std::string json) {
  if (control_.size() >= control_limit_) return false;
  control_.push_back(std::move(json));
  return true;
}

std::optional<Outbound> OutboundQueue::pop() {
  if (!control_.empty()) {
    Outbound out = std::move(control_.front());
    control_.pop_front();
    return out;
  }
  if (queued_data_ == 0) return std::nullopt;
  // The oldest head over the channels (a handful of channels: a linear scan).
  std::deque<Entry>* oldest = nullptr;
  for (auto& [id, ring] : channels_) {
    if (!ring.empty() && (oldest == nullptr || ring.front().order < oldest->front().order)) oldest = &ring;
  }
  Outbound out = std::move(oldest->front().message);
  oldest->pop_front();
  --queued_data_;
  return out;
}

void OutboundQueue::forget_channel(std::uint32_t channel_id) {
  const auto it = channels_.find(channel_id);
  if (it == channels_.end()) return;
  queued_data_ -= it->second.size();
  channels_.erase(it);
}

std::map<std::uint32_t, std::uint64_t> OutboundQueue::take_new_drops() {
  std::map<std::uint32_t, std::uint64_t> out;
  out.swap(new_drops_);
  return out;
}

}  // namespace tf::foxglove_ws
