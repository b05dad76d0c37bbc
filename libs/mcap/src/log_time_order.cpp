#include "tf/mcap/log_time_order.hpp"

#include <algorithm>
#include <limits>

namespace tf::mcap {

struct LogTimeOrder::LoadedChunk {
  struct Entry {
    MessageView view;      ///< data points into `arena` (set once the arena stops growing)
    std::size_t offset = 0;
  };
  std::vector<std::byte> arena;
  std::vector<Entry> entries;  ///< sorted by log time, stable
  std::size_t next = 0;
  std::uint64_t file_offset = 0;  ///< breaks ties between chunks: earlier in the file first
  std::uint64_t head_time() const { return entries[next].view.log_time_ns; }
};

LogTimeOrder::LogTimeOrder(const Reader& reader, std::uint64_t start_log_time_ns)
    : reader_(reader), start_ns_(start_log_time_ns) {
  for (const auto& ci : reader.summary().chunk_indexes) {
    if (ci.message_end_time_ns >= start_ns_) by_start_time_.push_back(&ci);
  }
  // Stable: chunks starting at the same time keep their file order.
  std::stable_sort(by_start_time_.begin(), by_start_time_.end(), [](const ChunkIndex* a, const ChunkIndex* b) {
    return a->message_start_time_ns < b->message_start_time_ns;
  });
}

LogTimeOrder::~LogTimeOrder() = default;

void LogTimeOrder::rewind() {
  next_chunk_ = 0;
  loaded_.clear();
  retired_.reset();
}

void LogTimeOrder::load(const ChunkIndex& chunk) {
  auto c = std::make_unique<LoadedChunk>();
  c->file_offset = chunk.chunk_start_offset;
  reader_.for_each_message_in_chunk(chunk, [&](const Channel&, const MessageView& m) {
    if (m.log_time_ns < start_ns_) return;
    LoadedChunk::Entry e{m, c->arena.size()};
    c->arena.insert(c->arena.end(), m.data.begin(), m.data.end());
    c->entries.push_back(e);
  });
  for (auto& e : c->entries) e.view.data = std::span<const std::byte>(c->arena).subspan(e.offset, e.view.data.size());
  std::stable_sort(c->entries.begin(), c->entries.end(), [](const LoadedChunk::Entry& a, const LoadedChunk::Entry& b) {
    return a.view.log_time_ns < b.view.log_time_ns;
  });
  if (!c->entries.empty()) loaded_.push_back(std::move(c));
}

void LogTimeOrder::load_due_chunks(std::uint64_t up_to_log_time_ns) {
  // A chunk that starts at or before the earliest pending message may hold an earlier
  // one (or an equal one stored before it), so it must be loaded before that one leaves.
  while (next_chunk_ < by_start_time_.size() && by_start_time_[next_chunk_]->message_start_time_ns <= up_to_log_time_ns)
    load(*by_start_time_[next_chunk_++]);
}

std::optional<MessageView> LogTimeOrder::next() {
  retired_.reset();
  while (true) {
    std::uint64_t earliest = std::numeric_limits<std::uint64_t>::max();
    for (const auto& c : loaded_) earliest = std::min(earliest, c->head_time());
    if (loaded_.empty()) {
      if (next_chunk_ == by_start_time_.size()) return std::nullopt;
      load(*by_start_time_[next_chunk_++]);  // may hold no message at or after the start
      continue;
    }
    const std::size_t before = next_chunk_;
    load_due_chunks(earliest);
    if (next_chunk_ == before) break;  // nothing new could precede `earliest`
  }
  auto best = loaded_.begin();
  for (auto it = loaded_.begin(); it != loaded_.end(); ++it) {
    const auto t = (*it)->head_time(), bt = (*best)->head_time();
    if (t < bt || (t == bt && (*it)->file_offset < (*best)->file_offset)) best = it;
  }
  LoadedChunk& c = **best;
  const MessageView m = c.entries[c.next++].view;
  if (c.next == c.entries.size()) {
    retired_ = std::move(*best);  // keeps m.data alive until the next call
    loaded_.erase(best);
  }
  return m;
}

}  // namespace tf::mcap
