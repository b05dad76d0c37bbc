#include "snapshot_receiver.hpp"

namespace tf::controller {

SnapshotReceiver::SnapshotReceiver(const dds::Participant& participant, const dds::QosOverrides& qos,
                                   std::size_t capacity)
    : reader_(participant, dds::topic_spec("esn_weights"), qos), weights_(capacity, 0.0) {
  sample_.readout_weights_rowmajor._buffer = weights_.data();
  sample_.readout_weights_rowmajor._maximum = static_cast<std::uint32_t>(weights_.size());
  sample_.readout_weights_rowmajor._length = 0;
  sample_.readout_weights_rowmajor._release = false;  // never realloc'd or freed by Cyclone
}

bool SnapshotReceiver::take_one() {
  while (true) {
    void* buffers[1] = {&sample_};
    dds_sample_info_t info;
    const dds_return_t n = dds::check(dds_take(reader_.handle(), buffers, &info, 1, 1), "taking a weight snapshot");
    if (n <= 0) return false;
    if (info.valid_data) {
      last_writer_ = info.publication_handle;
      return true;
    }
    // An invalid sample (e.g. the writer went away) carries no data: take the next.
  }
}

std::int32_t SnapshotReceiver::alive_writers() const {
  const std::int32_t alive = reader_.liveliness_changed_status().alive_count;
  if (alive > 0) ever_alive_ = true;
  return alive;
}

}  // namespace tf::controller
