#pragma once
// Which DDS writers of one topic belong to the adopted learner (LearnerAdoption): the
// writers of its participant are genuine, every other writer is foreign. A topic filter
// on Cyclone's receive thread drops the samples of writers already known to be foreign
// before they enter the reader's history (they can neither displace genuine samples nor
// grow the history), and counts them; a writer not classified yet is judged when its
// samples are taken (classify). Used for the learner's snapshots and residual reports.
//
// Threading: adopt, classify and refresh on one thread (the control loop's); the filter
// runs on Cyclone's receive thread and reads only atomics.
#include <dds/dds.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>

#include "tf/dds/discovery.hpp"

namespace tf::controller {

class AdoptedWriters {
 public:
  enum class Verdict : std::uint8_t { kUnknown, kGenuine, kForeign };

  AdoptedWriters() = default;
  AdoptedWriters(const AdoptedWriters&) = delete;
  AdoptedWriters& operator=(const AdoptedWriters&) = delete;

  /// The filter to set on the reader's topic (it must outlive the reader).
  dds_topic_filter filter();

  /// The participant whose writers are genuine; empty: none yet (nothing is judged).
  void adopt(const std::optional<dds::Guid>& learner);
  bool adopted() const { return learner_.has_value(); }

  /// The verdict on one writer of `reader` (first sight: looks its participant up, which
  /// allocates; a writer already gone is foreign).
  Verdict classify(dds_entity_t reader, dds_instance_handle_t writer);
  /// Classifies writers that matched since the last call (usually before their first
  /// sample arrives, so the filter can drop it).
  void refresh(dds_entity_t reader);

  /// Samples the filter dropped.
  std::uint64_t filtered() const { return filtered_.load(std::memory_order_relaxed); }

 private:
  // One writer seen on the topic: the filter reads writer and verdict (atomics); the
  // participant is the control thread's.
  struct WriterSlot {
    std::atomic<dds_instance_handle_t> writer{0};
    std::atomic<Verdict> verdict{Verdict::kUnknown};
    dds::Guid participant;
  };
  static constexpr std::size_t kWriterSlots = 32;

  Verdict verdict_for(const dds::Guid& participant) const;
  static bool accepts(const dds_sample_info_t* info, void* self);

  std::array<WriterSlot, kWriterSlots> slots_;
  std::atomic<std::uint64_t> filtered_{0};
  std::optional<dds::Guid> learner_;
  std::size_t next_slot_ = 0;
  std::uint32_t matched_total_ = 0;
};

}  // namespace tf::controller
