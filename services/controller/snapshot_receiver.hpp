#pragma once
// Receives the adopted learner's EsnWeightSnapshot samples into storage allocated once,
// at start-up, and refuses everything else before it is decoded:
//  - samples of any writer that does not belong to the adopted learner's participant
//    are foreign: a topic filter drops them on Cyclone's receive thread before they
//    enter the reader's history (so they can neither displace a genuine snapshot from
//    the keep-last-1 history nor grow it with new instances), and they are counted;
//  - the adopted learner's samples are taken as raw CDR and their fixed fields checked
//    against the local readout (tf/bridge/snapshot_cdr.hpp) before decoding: a weight
//    sequence longer than the readout, other sizes, or bytes that are not a complete
//    snapshot are refused (and reported to the caller) without decoding;
//  - a well-formed one is decoded into our sample, whose weight buffer is ours and
//    exactly the readout's size, so the control step allocates nothing on our side.
// Snapshots larger than the participant's MaxSampleSize never get this far: Cyclone drops
// them on receipt (tf/dds/wire_refusals.hpp counts them).
//
// Threading: take_each, adopt and the counters on one thread (the control loop's); the
// filter runs on Cyclone's receive thread and reads only atomics.
#include <dds/dds.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "adopted_writers.hpp"
#include "tf/bridge/snapshot.hpp"
#include "tf/bridge/snapshot_cdr.hpp"
#include "tf/dds/discovery.hpp"
#include "tf/dds/endpoint.hpp"

namespace tf::controller {

class SnapshotReceiver {
 public:
  /// feature_count x output_count: the local readout, whose weight count the storage holds.
  SnapshotReceiver(const dds::Participant& participant, const dds::QosOverrides& qos, std::uint32_t feature_count,
                   std::uint32_t output_count);
  SnapshotReceiver(const SnapshotReceiver&) = delete;
  SnapshotReceiver& operator=(const SnapshotReceiver&) = delete;

  /// The participant whose snapshot writers are genuine (the adopted learner); empty:
  /// none yet, snapshots wait in the reader's history (keep-last 1 per instance) until
  /// one is adopted.
  void adopt(const std::optional<dds::Guid>& learner);

  /// Takes every available snapshot, oldest first. Calls f(const esn::SnapshotView&,
  /// const bridge::SnapshotStats&) for each well-formed one of the adopted learner (the
  /// view is valid during the call only) and refused(esn::SnapshotDecision) for each of
  /// its snapshots refused from its bytes. Returns how many were delivered to f.
  template <class F, class Refused>
  std::size_t take_each(F&& f, Refused&& refused) {
    writers_.refresh(reader_.handle());
    std::size_t delivered = 0;
    if (!writers_.adopted()) return delivered;  // they wait in the history until a learner is adopted
    while (true) {
      const Taken t = take_one();
      if (t == Taken::kNone) break;
      if (t == Taken::kRefused) {
        refused(last_refusal_);
        continue;
      }
      f(bridge::snapshot_view(sample_), bridge::snapshot_stats(sample_));
      ++delivered;
    }
    return delivered;
  }

  /// Snapshots of other writers, dropped by the filter or when taken.
  std::uint64_t foreign() const { return writers_.filtered() + foreign_taken_; }

  /// The DDS writer of the snapshot last delivered (a restarted learner has a new one).
  dds_instance_handle_t writer_of_last_snapshot() const { return last_writer_; }

  dds::Reader<trustfly_EsnWeightSnapshot>& reader() { return reader_; }
  /// Where the weights land; exposed so tests can check that it never moves.
  const double* storage() const { return weights_.data(); }

 private:
  enum class Taken { kNone, kDelivered, kRefused };

  Taken take_one();

  std::uint32_t feature_count_;
  std::uint32_t output_count_;
  // What the filter reads, declared before the reader so that it outlives it.
  AdoptedWriters writers_;
  dds_topic_filter filter_;
  dds::Reader<trustfly_EsnWeightSnapshot> reader_;
  std::vector<double> weights_;
  trustfly_EsnWeightSnapshot sample_{};
  std::uint64_t foreign_taken_ = 0;
  esn::SnapshotDecision last_refusal_ = esn::SnapshotDecision::kAccept;
  dds_instance_handle_t last_writer_ = 0;
};

}  // namespace tf::controller
