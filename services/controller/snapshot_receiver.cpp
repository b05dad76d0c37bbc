#include "snapshot_receiver.hpp"

#include <algorithm>
#include <cstddef>

#include "tf/dds/matched.hpp"
#include "tf/dds/serialized.hpp"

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
  const std::uint32_t matched_total = dds::publications_matched_total(reader_.handle());
  if (matched_total == matched_total_) return;
  matched_total_ = matched_total;
  std::array<dds_instance_handle_t, kWriterSlots> writers{};
  const std::size_t n = dds::matched_publications(reader_.handle(), writers);
  for (std::size_t i = 0; i < n; ++i) classify(writers[i]);
}

SnapshotReceiver::Taken SnapshotReceiver::take_one() {
  while (true) {
    Taken taken = Taken::kNone;  // stays so for a sample that is skipped: take the next
    const bool any = dds::take_serialized(reader_, [&](const dds::SerializedSample& cdr, const dds_sample_info_t& info) {
      if (!info.valid_data) return;  // e.g. the writer went away: no data
      if (classify(info.publication_handle) != Verdict::kGenuine) {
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

std::int32_t SnapshotReceiver::alive_writers() const {
  const std::int32_t alive = reader_.liveliness_changed_status().alive_count;
  if (alive > 0) ever_alive_ = true;
  return alive;
}

}  // namespace tf::controller
