#pragma once
// Messages of an indexed file in log-time order across chunks, holding only the chunks
// whose time ranges overlap the current position (one chunk for a file whose chunks do
// not overlap, as the logger writes them). Equal log times keep the file's order, so
// every channel's messages come out in the order they were stored. Used by replay.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "tf/mcap/reader.hpp"

namespace tf::mcap {

class LogTimeOrder {
 public:
  /// Messages with log time >= `start_log_time_ns` only.
  explicit LogTimeOrder(const Reader& reader, std::uint64_t start_log_time_ns = 0);
  ~LogTimeOrder();
  LogTimeOrder(const LogTimeOrder&) = delete;
  LogTimeOrder& operator=(const LogTimeOrder&) = delete;

  /// The next message, or nullopt after the last; its data stays valid until the next call.
  std::optional<MessageView> next();
  /// Starts over from the first message (for replay --loop).
  void rewind();

 private:
  struct LoadedChunk;
  void load_due_chunks(std::uint64_t up_to_log_time_ns);
  void load(const ChunkIndex& chunk);

  const Reader& reader_;
  std::uint64_t start_ns_;
  std::vector<const ChunkIndex*> by_start_time_;  ///< chunk indexes sorted by message_start_time
  std::size_t next_chunk_ = 0;                    ///< first of by_start_time_ not loaded yet
  std::vector<std::unique_ptr<LoadedChunk>> loaded_;  ///< chunks with messages left
  std::unique_ptr<LoadedChunk> retired_;          ///< holds the data of the last message handed out
};

}  // namespace tf::mcap
