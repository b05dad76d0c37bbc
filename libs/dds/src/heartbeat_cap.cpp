#include "tf/dds/heartbeat_cap.hpp"

#include <cstring>
#include <stdexcept>

#include "trustfly.h"

namespace tf::dds {

HeartbeatCap::HeartbeatCap(std::size_t max_keys) : max_keys_(max_keys) {
  if (max_keys == 0) throw std::invalid_argument("HeartbeatCap: max_keys must be > 0");
  keys_.reserve(max_keys);
}

dds_topic_filter HeartbeatCap::filter() {
  dds_topic_filter f{};
  f.mode = DDS_TOPIC_FILTER_SAMPLE_ARG;
  f.f.sample_arg = &HeartbeatCap::accepts;
  f.arg = this;
  return f;
}

bool HeartbeatCap::accepts(const void* sample, void* self) {
  return static_cast<HeartbeatCap*>(self)->admit(*static_cast<const trustfly_ServiceHeartbeat*>(sample));
}

bool HeartbeatCap::admit(const trustfly_ServiceHeartbeat& beat) {
  static_assert(sizeof(Key::service_name) == sizeof(beat.service_name));
  std::lock_guard lock(mutex_);
  for (const Key& k : keys_) {
    if (k.vehicle_id == beat.vehicle_id && k.pid == beat.pid &&
        std::strncmp(k.service_name.data(), beat.service_name, sizeof beat.service_name) == 0)
      return true;
  }
  if (keys_.size() >= max_keys_) {
    refused_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  Key& k = keys_.emplace_back();
  k.vehicle_id = beat.vehicle_id;
  k.pid = beat.pid;
  // The bytes after the terminator are not part of the name (strncmp above stops there).
  std::memcpy(k.service_name.data(), beat.service_name, strnlen(beat.service_name, sizeof beat.service_name));
  return true;
}

std::size_t HeartbeatCap::keys() const {
  std::lock_guard lock(mutex_);
  return keys_.size();
}

}  // namespace tf::dds
