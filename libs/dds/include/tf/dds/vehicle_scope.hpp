#pragma once
// Vehicle scope: a participant that serves one vehicle of a fleet reads only that
// vehicle's samples. Every topic type carries its vehicle_id key first (idl/trustfly.idl),
// and every reader of a per-vehicle topic the participant creates gets a Cyclone topic
// filter that refuses the other vehicles' samples before they enter its history: the
// services' loops never see them, and no service compares ids per sample. The filter
// counts what it refused (per reader and for the participant).
//
// Fleet-wide topics (is_per_vehicle() false: the heartbeat) stay unfiltered: the
// launcher, `trustfly status` and the learner adoption look at every vehicle's services.
#include <dds/dds.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "tf/dds/topic_table.hpp"

namespace tf::dds {

/// Whether readers of this topic are scoped to the participant's vehicle: every topic
/// but the heartbeat.
bool is_per_vehicle(const TopicSpec& spec);

/// The vehicle a participant serves and the count of other vehicles' samples its
/// readers refused (shared by the participant and its readers: it outlives both).
struct VehicleScope {
  explicit VehicleScope(std::uint32_t id) : vehicle_id(id) {}
  const std::uint32_t vehicle_id;
  std::atomic<std::uint64_t> foreign_dropped{0};
};

/// One reader's filter: the vehicle check, then the reader's own filter (if any). Lives
/// at a fixed address for as long as the reader (Cyclone keeps the pointer).
struct ScopedFilter {
  std::shared_ptr<VehicleScope> scope;
  dds_topic_filter inner{};  ///< mode DDS_TOPIC_FILTER_NONE: none
  std::atomic<std::uint64_t> foreign_dropped{0};

  /// The reader's own filter on a sample of our vehicle.
  bool inner_accepts(const void* sample, const dds_sample_info_t* info) const;
  /// Counts a refused sample of another vehicle.
  void count_foreign() {
    foreign_dropped.fetch_add(1, std::memory_order_relaxed);
    scope->foreign_dropped.fetch_add(1, std::memory_order_relaxed);
  }
};

/// "; N samples of other vehicles dropped" when N > 0, else "": for a service's final
/// heartbeat and log line.
std::string foreign_vehicle_note(std::uint64_t dropped);

/// The Cyclone filter for type T (its first member is the vehicle_id key).
template <class T>
bool scoped_accepts(const void* sample, const dds_sample_info_t* info, void* arg) {
  auto* f = static_cast<ScopedFilter*>(arg);
  if (static_cast<const T*>(sample)->vehicle_id != f->scope->vehicle_id) {
    f->count_foreign();
    return false;
  }
  return f->inner_accepts(sample, info);
}

template <class T>
dds_topic_filter scoped_filter_of(ScopedFilter& f) {
  dds_topic_filter filter{};
  filter.mode = DDS_TOPIC_FILTER_SAMPLE_SAMPLEINFO_ARG;
  filter.f.sample_sampleinfo_arg = &scoped_accepts<T>;
  filter.arg = &f;
  return filter;
}

}  // namespace tf::dds
