#include "adopted_writers.hpp"

#include <algorithm>

#include "tf/dds/matched.hpp"

namespace tf::controller {

dds_topic_filter AdoptedWriters::filter() {
  dds_topic_filter filter{};
  filter.mode = DDS_TOPIC_FILTER_SAMPLEINFO_ARG;
  filter.f.sampleinfo_arg = &AdoptedWriters::accepts;
  filter.arg = this;
  return filter;
}

bool AdoptedWriters::accepts(const dds_sample_info_t* info, void* arg) {
  auto* self = static_cast<AdoptedWriters*>(arg);
  for (const WriterSlot& slot : self->slots_) {
    if (slot.writer.load(std::memory_order_acquire) != info->publication_handle) continue;
    if (slot.verdict.load(std::memory_order_acquire) != Verdict::kForeign) return true;
    self->filtered_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  return true;  // a writer not classified yet: into the history, judged when taken
}

AdoptedWriters::Verdict AdoptedWriters::verdict_for(const dds::Guid& participant) const {
  // No learner adopted yet: nothing is judged (and nothing taken) until one is.
  if (!learner_) return Verdict::kUnknown;
  return learner_->same_participant(participant) ? Verdict::kGenuine : Verdict::kForeign;
}

void AdoptedWriters::adopt(const std::optional<dds::Guid>& learner) {
  learner_ = learner;
  for (WriterSlot& slot : slots_) {
    if (slot.writer.load(std::memory_order_relaxed) != 0)
      slot.verdict.store(verdict_for(slot.participant), std::memory_order_release);
  }
}

AdoptedWriters::Verdict AdoptedWriters::classify(dds_entity_t reader, dds_instance_handle_t writer) {
  for (const WriterSlot& slot : slots_) {
    if (slot.writer.load(std::memory_order_relaxed) == writer) return slot.verdict.load(std::memory_order_relaxed);
  }
  const std::optional<dds_guid_t> owner = dds::publishing_participant(reader, writer);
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

void AdoptedWriters::refresh(dds_entity_t reader) {
  const std::uint32_t matched_total = dds::publications_matched_total(reader);
  if (matched_total == matched_total_) return;
  matched_total_ = matched_total;
  std::array<dds_instance_handle_t, kWriterSlots> writers{};
  const std::size_t n = dds::matched_publications(reader, writers);
  for (std::size_t i = 0; i < n; ++i) classify(reader, writers[i]);
}

}  // namespace tf::controller
