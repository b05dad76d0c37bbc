#pragma once
// A chunked, indexed MCAP writer: Header; top-level Schema and Channel records as they are
// added; Chunks (compression "") each followed by one MessageIndex per channel in it;
// DataEnd with the data-section CRC; a summary with Schema, Channel, Statistics and
// ChunkIndex groups and their SummaryOffset records; Footer with the summary CRC.
//
// Memory is bounded by one chunk, however long the file: a chunk is written and flushed
// to the operating system as soon as its records reach `chunk_size_bytes`, so a crash
// loses at most the open chunk, and `recover()` (recover.hpp) rebuilds the summary from
// the complete ones. The one summary group that grows with the file, a ChunkIndex per
// chunk (73 + 10 x channels bytes encoded), is not kept in memory: each is encoded once
// and appended to an anonymous spill file in the output's directory (O_TMPFILE, so a
// crash leaves nothing behind), which close() copies into the summary. What stays in
// memory grows only with the number of channels, schemas and metadata records.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "tf/mcap/records.hpp"

namespace tf::mcap {

struct WriterOptions {
  /// A chunk is closed once its uncompressed records reach this many bytes.
  std::uint64_t chunk_size_bytes = 1u << 20;
  std::string profile;  ///< Header profile; "" for DDS data (no well-known profile)
  std::string library = "trustfly-mcap";
  /// Throws std::invalid_argument naming the field and the accepted range.
  void validate() const;
};

class Writer {
 public:
  /// Creates (truncates) the file and writes the magic and the Header.
  explicit Writer(const std::filesystem::path& path, WriterOptions options = {});
  /// Finalises the file if close() was not called; errors are dropped (call close()).
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Registers a schema; returns its id (1, 2, ...).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, std::span<const std::byte> data);
  /// Registers a channel on a known schema (or 0: no schema); returns its id (0, 1, ...).
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const Metadata& metadata);

  /// Appends a message with the next sequence number of its channel.
  void write_message(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                     std::span<const std::byte> data);
  /// Appends a message as given (sequence included), e.g. when recovering a file.
  void write_message(const MessageView& message);

  /// Appends a top-level Metadata record (outside the chunks), indexed in the summary.
  void write_metadata(const std::string& name, const Metadata& metadata);
  /// Appends a top-level Attachment record (outside the chunks), indexed in the summary.
  void write_attachment(const Attachment& attachment);

  /// Closes the open chunk (if any) and hands the bytes to the operating system.
  void flush();
  /// Writes the open chunk, DataEnd, the summary and the Footer, and closes the file.
  void close();

  bool is_open() const noexcept { return file_ != nullptr; }
  const Statistics& statistics() const noexcept { return statistics_; }
  /// Bytes written to the file so far (the open chunk not included).
  std::uint64_t bytes_written() const noexcept { return offset_; }
  /// Encoded ChunkIndex bytes spilled so far (on disk, not in memory): the summary's
  /// growth with the file's length.
  std::uint64_t chunk_index_bytes() const noexcept { return chunk_index_bytes_; }
  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  void write_bytes(std::span<const std::byte> bytes, bool data_section);
  void write_chunk();
  void require_open(const char* action) const;
  void write_summary();

  std::filesystem::path path_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<std::uint32_t> next_sequence_;  ///< per channel id
  std::FILE* chunk_index_spill_ = nullptr;  ///< encoded ChunkIndex records, in file order
  std::uint64_t chunk_index_bytes_ = 0;
  std::vector<MetadataIndex> metadata_indexes_;
  std::vector<AttachmentIndex> attachment_indexes_;
  Statistics statistics_;

  // The open chunk.
  std::vector<std::byte> chunk_records_;
  // Per channel id: (log time, offset in the chunk) of its messages in the open chunk.
  // Cleared, not freed, after each chunk, so the steady state allocates nothing.
  std::vector<std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_message_index_;
  std::uint64_t chunk_start_ns_ = 0;
  std::uint64_t chunk_end_ns_ = 0;
  std::vector<std::byte> scratch_;
};

}  // namespace tf::mcap
