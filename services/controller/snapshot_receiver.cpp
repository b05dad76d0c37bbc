#include "snapshot_receiver.hpp"

#include <dds/ddsi/ddsi_serdata.h>

#include <algorithm>
#include <cstddef>


namespace tf::controller {
namespace {

// The controller's reader orders by reception: a writer's clock must not decide what the
// history keeps (a sample stamped in the future would make the genuine ones "older").
dds::QosOverrides reader_qos(dds::QosOverrides qos) {
  qos.destination_order = dds::DestinationOrder::kByReceptionTimestamp;
  return qos;
}

}  // namespace

SnapshotReceiver::SnapshotReceiver(const dds::Participant& participant, const dds::QosOverrides& qos,
                                   std::uint32_t feature_count, std::uint32_t output_count)
    : feature_count_(feature_count),
      output_count_(output_count),
      filter_(writers_.filter()),
      reader_(participant, dds::topic_spec("esn_weights"), reader_qos(qos), &filter_),
      weights_(std::size_t{feature_count} * output_count, 0.0) {
  sample_.readout_weights_rowmajor._buffer = weights_.data();
  sample_.readout_weights_rowmajor._maximum = static_cast<std::uint32_t>(weights_.size());
  sample_.readout_weights_rowmajor._length = 0;
  sample_.readout_weights_rowmajor._release = false;  // never realloc'd or freed by Cyclone
}

void SnapshotReceiver::adopt(const std::optional<dds::Guid>& learner) { writers_.adopt(learner); }

SnapshotReceiver::Taken SnapshotReceiver::take_one() {
  while (true) {
    ddsi_serdata* serdata = nullptr;
    dds_sample_info_t info;
    const dds_return_t n =
        dds::check(dds_takecdr(reader_.handle(), &serdata, 1, &info, DDS_ANY_STATE), "taking a weight snapshot");
    if (n <= 0) return Taken::kNone;
    // An invalid sample (e.g. the writer went away) carries no data: take the next.
    if (!info.valid_data) {
      ddsi_serdata_unref(serdata);
      continue;
    }
    if (writers_.classify(reader_.handle(), info.publication_handle) != AdoptedWriters::Verdict::kGenuine) {
      ++foreign_taken_;
      ddsi_serdata_unref(serdata);
      continue;
    }
    // The fixed fields first: sizes are checked before anything is decoded.
    std::array<std::byte, bridge::kSnapshotCdrPrefixBytes> prefix{};
    const std::size_t size = ddsi_serdata_size(serdata);
    const std::size_t prefix_size = std::min(size, prefix.size());
    ddsi_serdata_to_ser(serdata, 0, prefix_size, prefix.data());
    last_refusal_ = bridge::check_snapshot_cdr(std::span(prefix.data(), prefix_size), size, feature_count_,
                                               output_count_);
    // Exactly the readout's weight count: decoded in place, into our buffer.
    if (last_refusal_ == esn::SnapshotDecision::kAccept && !ddsi_serdata_to_sample(serdata, &sample_, nullptr, nullptr))
      last_refusal_ = esn::SnapshotDecision::kMalformed;
    ddsi_serdata_unref(serdata);
    if (last_refusal_ != esn::SnapshotDecision::kAccept) return Taken::kRefused;
    last_writer_ = info.publication_handle;
    return Taken::kDelivered;
  }
}

}  // namespace tf::controller
