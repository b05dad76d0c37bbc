#pragma once
// A bound on how many services a heartbeat reader tracks. Every distinct (vehicle,
// service name, pid) on trustfly/service/heartbeat would otherwise become an entry in
// the tools that list services (`trustfly status`, the launcher's run monitor) and an
// instance in their DDS reader: a program writing heartbeats under ever new names or pids
// grows them without bound. HeartbeatCap is a topic filter (set on the reader's topic, so
// it runs on Cyclone's receive thread before a sample enters the history): the first
// max_keys distinct keys are admitted, later heartbeats of known keys too, and
// heartbeats of any further key are dropped and counted. What is tracked stays within
// max_keys entries; the genuine services of a run are tracked as long as they beat
// before the cap is full (a flood that fills it first hides them: the tools say so).
#include <dds/dds.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

#include "trustfly.h"

namespace tf::dds {

class HeartbeatCap {
 public:
  static constexpr std::size_t kDefaultMaxKeys = 256;

  explicit HeartbeatCap(std::size_t max_keys = kDefaultMaxKeys);
  HeartbeatCap(const HeartbeatCap&) = delete;
  HeartbeatCap& operator=(const HeartbeatCap&) = delete;

  /// The filter for a Reader<trustfly_ServiceHeartbeat>; `this` must outlive the reader.
  dds_topic_filter filter();

  /// Admits a heartbeat (what the filter does; thread-safe, no allocation).
  bool admit(const trustfly_ServiceHeartbeat& beat);

  std::size_t max_keys() const { return max_keys_; }
  std::size_t keys() const;
  /// Heartbeats dropped because the cap was full.
  std::uint64_t refused() const { return refused_.load(std::memory_order_relaxed); }

 private:
  struct Key {
    std::uint32_t vehicle_id = 0;
    std::int32_t pid = 0;
    std::array<char, 64> service_name{};
  };
  static bool accepts(const void* sample, void* self);

  std::size_t max_keys_;
  mutable std::mutex mutex_;
  std::vector<Key> keys_;  // reserved up front: admit never allocates
  std::atomic<std::uint64_t> refused_{0};
};

}  // namespace tf::dds
