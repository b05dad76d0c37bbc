#include "snapshot_receiver.hpp"

#include <algorithm>
#include <cstddef>

#include "tf/dds/serialized.hpp"

namespace tf::controller {

SnapshotReceiver::SnapshotReceiver(const dds::Participant& participant, const dds::QosOverrides& qos,
                                   std::uint32_t feature_count, std::uint32_t output_count)
    : feature_count_(feature_count),
      output_count_(output_count),
      filter_(writers_.filter()),
      reader_(participant, dds::topic_spec("esn_weights"), qos, &filter_),
      weights_(std::size_t{feature_count} * output_count, 0.0) {
  sample_.readout_weights_rowmajor._buffer = weights_.data();
  sample_.readout_weights_rowmajor._maximum = static_cast<std::uint32_t>(weights_.size());
  sample_.readout_weights_rowmajor._length = 0;
  sample_.readout_weights_rowmajor._release = false;  // never realloc'd or freed by Cyclone
}

void SnapshotReceiver::adopt(const std::optional<dds::Guid>& learner) { writers_.adopt(learner); }

SnapshotReceiver::Taken SnapshotReceiver::take_one() {
  while (true) {
    Taken taken = Taken::kNone;  // stays so for a sample that is skipped: take the next
    const bool any = dds::take_serialized(reader_, [&](const dds::SerializedSample& cdr, const dds_sample_info_t& info) {
      if (!info.valid_data) return;  // e.g. the writer went away: no data
      if (writers_.classify(reader_.handle(), info.publication_handle) != AdoptedWriters::Verdict::kGenuine) {
        ++foreign_taken_;
        return;
      }
      // The fixed fields first: sizes are checked before anything is decoded.
      std::array<std::byte, bridge::kSnapshotCdrPrefixBytes> prefix{};
      const std::size_t prefix_size = cdr.copy_prefix(prefix);
      last_refusal_ = bridge::check_snapshot_cdr(std::span(prefix.data(), prefix_size), cdr.size(), feature_count_,
                                                 output_count_);
      // Exactly the readout's weight count: decoded in place, into our buffer.
      if (last_refusal_ == esn::SnapshotDecision::kAccept && !cdr.decode_into(sample_))
        last_refusal_ = esn::SnapshotDecision::kMalformed;
      if (last_refusal_ != esn::SnapshotDecision::kAccept) {
        taken = Taken::kRefused;
        return;
      }
      last_writer_ = info.publication_handle;
      taken = Taken::kDelivered;
    });
    if (!any) return Taken::kNone;
    if (taken != Taken::kNone) return taken;
  }
}

}  // namespace tf::controller
