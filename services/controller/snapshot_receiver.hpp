#pragma once
// Receives EsnWeightSnapshot samples into storage allocated once, at start-up: the sample
// and its weight buffer are ours, and Cyclone deserialises into them (a sequence whose
// _maximum covers the length is filled in place; a longer one is cut at _maximum, which
// the snapshot check then refuses for its dimensions). So taking a snapshot in the control
// step allocates nothing on our side, unlike a loaned take.
#include <cstdint>
#include <vector>

#include "tf/bridge/snapshot.hpp"
#include "tf/dds/endpoint.hpp"

namespace tf::controller {

class SnapshotReceiver {
 public:
  /// capacity: the weight count of the local readout (output_count * feature_count).
  SnapshotReceiver(const dds::Participant& participant, const dds::QosOverrides& qos, std::size_t capacity);
  SnapshotReceiver(const SnapshotReceiver&) = delete;
  SnapshotReceiver& operator=(const SnapshotReceiver&) = delete;

  /// Takes every available snapshot, oldest first, calling f(const esn::SnapshotView&,
  /// const bridge::SnapshotStats&) for each (the view is valid during the call only).
  /// Returns how many were delivered.
  template <class F>
  std::size_t take_each(F&& f) {
    std::size_t delivered = 0;
    while (take_one()) {
      f(bridge::snapshot_view(sample_), bridge::snapshot_stats(sample_));
      ++delivered;
    }
    return delivered;
  }

  /// Writers of the topic currently alive (DDS liveliness; the table's lease), and
  /// whether one ever was.
  std::int32_t alive_writers() const;
  bool ever_alive() const { return ever_alive_; }

  /// The DDS writer of the snapshot last delivered (a restarted learner has a new one).
  dds_instance_handle_t writer_of_last_snapshot() const { return last_writer_; }

  dds::Reader<trustfly_EsnWeightSnapshot>& reader() { return reader_; }
  /// Where the weights land; exposed so tests can check that it never moves.
  const double* storage() const { return weights_.data(); }

 private:
  bool take_one();

  dds::Reader<trustfly_EsnWeightSnapshot> reader_;
  std::vector<double> weights_;
  trustfly_EsnWeightSnapshot sample_{};
  dds_instance_handle_t last_writer_ = 0;
  mutable bool ever_alive_ = false;
};

}  // namespace tf::controller
