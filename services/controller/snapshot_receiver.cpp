#include "snapshot_receiver.hpp"

#include <dds/ddsi/ddsi_serdata.h>

#include <algorithm>
#include <cstddef>

#include "tf/dds/matched.hpp"

namespace tf::controller {
namespace {

// The controller's reader orders by reception: a writer's clock must not decide what the
// history keeps (a sample stamped in the future would make the genuine ones "older").
dds::QosOverrides reader_qos(dds::QosOverrides qos) {
  qos.destination_order = dds::DestinationOrder::kByReceptionTimestamp;
  return qos;
}

}  // namespace

dds_topic_filter SnapshotReceiver::writer_filter() {
  dds_topic_filter filter{};
  filter.mode = DDS_TOPIC_FILTER_SAMPLEINFO_ARG;
  filter.f.sampleinfo_arg = &SnapshotReceiver::filter;
  filter.arg = this;
  return filter;
}

SnapshotReceiver::SnapshotReceiver(const dds::Participant& participant, const dds::QosOverrides& qos,
                                   std::uint32_t feature_count, std::uint32_t output_count)
    : feature_count_(feature_count),
      output_count_(output_count),
      filter_(writer_filter()),
      reader_(participant, dds::topic_spec("esn_weights"), reader_qos(qos), &filter_),
      weights_(std::size_t{feature_count} * output_count, 0.0) {
  sample_.readout_weights_rowmajor._buffer = weights_.data();
  sample_.readout_weights_rowmajor._maximum = static_cast<std::uint32_t>(weights_.size());
  sample_.readout_weights_rowmajor._length = 0;
  sample_.readout_weights_rowmajor._release = false;  // never realloc'd or freed by Cyclone
}

bool SnapshotReceiver::filter(const dds_sample_info_t* info, void* arg) {
  auto* self = static_cast<SnapshotReceiver*>(arg);
  for (const WriterSlot& slot : self->slots_) {
    if (slot.writer.load(std::memory_order_acquire) != info->publication_handle) continue;
    if (slot.verdict.load(std::memory_order_acquire) != Verdict::kForeign) return true;
    self->foreign_filtered_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  return true;  // a writer not classified yet: into the history, judged when taken
}

SnapshotReceiver::Verdict SnapshotReceiver::verdict_for(const dds::Guid& participant) const {
  // No learner adopted yet: nothing is judged (and nothing taken) until one is.
  if (!learner_) return Verdict::kUnknown;
  return learner_->same_participant(participant) ? Verdict::kGenuine : Verdict::kForeign;
}

void SnapshotReceiver::adopt(const std::optional<dds::Guid>& learner) {
  learner_ = learner;
  for (WriterSlot& slot : slots_) {
    if (slot.writer.load(std::memory_order_relaxed) != 0)
      slot.verdict.store(verdict_for(slot.participant), std::memory_order_release);
  }
}

SnapshotReceiver::Verdict SnapshotReceiver::classify(dds_instance_handle_t writer) {
  for (const WriterSlot& slot : slots_) {
    if (slot.writer.load(std::memory_order_relaxed) == writer) return slot.verdict.load(std::memory_order_relaxed);
  }
  // First sight of this writer (allocates: discovery data). A writer already gone has
  // no participant any more: foreign.
  const std::optional<dds_guid_t> owner = dds::publishing_participant(reader_.handle(), writer);
  if (!owner) return Verdict::kForeign;
  WriterSlot& slot = slots_[next_slot_];
  next_slot_ = (next_slot_ + 1) % kWriterSlots;
  slot.writer.store(0, std::memory_order_release);  // the filter ignores the slot meanwhile
  slot.participant = dds::Guid::from(*owner);
  const Verdict v = verdict_for(slot.participant);
  slot.verdict.store(v, std::memory_order_release);
  slot.writer.store(writer, std::memory_order_release);
  return v;
}

void SnapshotReceiver::refresh_writers() {
  // Writers are classified when they match, usually before their first sample.
  dds_subscription_matched_status_t matched{};
  if (dds_get_subscription_matched_status(reader_.handle(), &matched) < 0 || matched.total_count == matched_total_)
    return;
  matched_total_ = matched.total_count;
  std::array<dds_instance_handle_t, kWriterSlots> writers{};
  const dds_return_t n = dds_get_matched_publications(reader_.handle(), writers.data(), writers.size());
  for (dds_return_t i = 0; i < std::min<dds_return_t>(n, static_cast<dds_return_t>(writers.size())); ++i)
    classify(writers[static_cast<std::size_t>(i)]);
}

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
    if (classify(info.publication_handle) != Verdict::kGenuine) {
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

std::int32_t SnapshotReceiver::alive_writers() const {
  const std::int32_t alive = reader_.liveliness_changed_status().alive_count;
  if (alive > 0) ever_alive_ = true;
  return alive;
}

}  // namespace tf::controller
