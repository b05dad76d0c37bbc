#pragma once
// Reading MCAP files: the indexed path (footer -> summary -> chunks), as Foxglove and
// @mcap/core read them, and a full validation pass. Every problem throws FormatError
// naming the file and the byte offset.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "tf/mcap/error.hpp"
#include "tf/mcap/records.hpp"

namespace tf::mcap {

namespace detail {
class FileSource;
}

/// What the summary section says about a file.
struct Summary {
  Header header;
  Footer footer;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::vector<ChunkIndex> chunk_indexes;  ///< in file order
  std::optional<Statistics> statistics;
  std::vector<SummaryOffset> summary_offsets;
  std::vector<MetadataIndex> metadata_indexes;  ///< in file order
  std::vector<AttachmentIndex> attachment_indexes;  ///< in file order
  std::uint64_t file_size = 0;
};

class Reader {
 public:
  /// Opens the file and reads the magic, Header, Footer and summary (checking the
  /// summary CRC and the summary offsets). A file without a summary ("not indexed", e.g.
  /// from a crashed writer) throws FormatError that says to run `trustfly log recover`.
  explicit Reader(const std::filesystem::path& path);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  const Summary& summary() const noexcept { return summary_; }

  using MessageCallback = std::function<void(const Channel&, const MessageView&)>;
  /// Every message, chunk by chunk in file order (through the chunk indexes), each chunk's
  /// CRC checked. The data span is valid during the call only.
  void for_each_message(const MessageCallback& callback) const;
  /// The messages of one chunk of summary().chunk_indexes, in the order they are stored,
  /// after checking the chunk's CRC (for readers that merge chunks by log time).
  void for_each_message_in_chunk(const ChunkIndex& chunk, const MessageCallback& callback) const;

  /// Every Metadata record the summary indexes, in file order.
  std::vector<MetadataRecord> metadata() const;
  /// Every Attachment record the summary indexes, in file order, each CRC checked.
  std::vector<Attachment> attachments() const;

 private:
  void read_summary();
  std::unique_ptr<detail::FileSource> file_;
  Summary summary_;
};

/// The result of a full check.
struct ValidationReport {
  std::uint64_t message_count = 0;
  std::uint64_t chunk_count = 0;
  std::size_t schema_count = 0;
  std::size_t channel_count = 0;
  std::uint64_t file_size = 0;
};

/// Checks everything: magic at both ends; every record's framing; Header first; every
/// chunk's CRC and each MessageIndex against its chunk; the data-section CRC; the summary
/// CRC; the Statistics, ChunkIndex and SummaryOffset records against what the data
/// section holds. Throws FormatError at the first problem.
ValidationReport validate(const std::filesystem::path& path);

}  // namespace tf::mcap
