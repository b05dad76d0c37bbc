#pragma once
// QoS built from the topic table, with the few per-run adjustments services need.
#include <dds/dds.h>

#include <chrono>
#include <optional>

#include "tf/dds/topic_table.hpp"

namespace tf::dds {

/// Owning wrapper of a dds_qos_t.
class Qos {
 public:
  Qos();
  ~Qos();
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  Qos(Qos&& other) noexcept;
  Qos& operator=(Qos&& other) noexcept;

  const dds_qos_t* get() const noexcept { return qos_; }
  dds_qos_t* get() noexcept { return qos_; }

 private:
  dds_qos_t* qos_;
};

/// How a service deviates from the table for one run.
struct QosOverrides {
  /// Replace the table's deadline (zero: no deadline). Lockstep runs pass zero.
  std::optional<std::chrono::nanoseconds> deadline;
  /// Replace the keep-last depth (0: keep all), e.g. the logger keeps all.
  std::optional<std::int32_t> history_depth;
  /// Serve this many newest samples of a volatile table topic to readers that match late
  /// (transient-local durability for this run; 0 or unset: the table's durability).
  /// Lockstep streams use it so that a reader whose match the writer sees only after the
  /// first steps (matching is discovered per side) still receives them from step 0, and
  /// the writer's memory stays bounded however long the run.
  std::optional<std::int32_t> late_joiner_depth;
  /// Replace the table's destination order. A reader that must not let one writer's
  /// clock decide what it keeps (a sample stamped in the future would make every later
  /// sample of the instance "older" and dropped) orders by reception.
  std::optional<DestinationOrder> destination_order;
  /// How long a reliable write may block when the history is full.
  std::chrono::nanoseconds max_blocking{std::chrono::milliseconds(100)};
};

/// The QoS of the table row, adjusted by the overrides; the same for writer and reader
/// so that what one offers the other can request.
Qos make_qos(const TopicSpec& spec, const QosOverrides& overrides = {});

/// What our readers request: make_qos, except that the destination order is by
/// reception unless the overrides say otherwise. Writers still offer the table's order
/// (a reader asking for by-source still matches them), and a reader asking for
/// by-reception matches either. With by-source order a single sample stamped in the
/// future by any writer of the instance (forged, or a wrong clock) makes Cyclone drop
/// every later genuine sample of it as "older": one sample would starve the reader
/// (issue 16, docs/trust.md). Each instance of our streams has one genuine writer, whose
/// samples arrive in the order written, so by-reception changes nothing else.
Qos make_reader_qos(const TopicSpec& spec, const QosOverrides& overrides = {});

}  // namespace tf::dds
