#pragma once
// The MCAP records this library reads and writes (https://mcap.dev/spec). Every record
// on disk is: opcode (uint8), content length (uint64 LE), content. Times are nanoseconds.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace tf::mcap {

/// 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n': opens and closes every file.
inline constexpr std::array<unsigned char, 8> kMagic{0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
/// Bytes of a record's opcode + length prefix.
inline constexpr std::uint64_t kRecordPrefixBytes = 9;
/// Footer content: summary_start, summary_offset_start, summary_crc.
inline constexpr std::uint64_t kFooterContentBytes = 8 + 8 + 4;
/// The smallest valid file: magic, header (two empty strings), data end, footer, magic.
inline constexpr std::uint64_t kFooterRecordBytes = kRecordPrefixBytes + kFooterContentBytes;

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// "Header", "Chunk", ... or "unknown opcode 0x42" for error messages.
std::string opcode_name(std::uint8_t opcode);

struct Header {
  std::string profile;
  std::string library;
};

struct Footer {
  std::uint64_t summary_start = 0;         ///< 0: no summary section
  std::uint64_t summary_offset_start = 0;  ///< 0: no summary offset records
  std::uint32_t summary_crc = 0;           ///< 0: not computed
};

struct Schema {
  std::uint16_t id = 0;  ///< 0 is reserved ("no schema")
  std::string name;
  std::string encoding;
  std::vector<std::byte> data;
};

using Metadata = std::map<std::string, std::string>;

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  Metadata metadata;
};

/// A message whose payload lives elsewhere (in a chunk buffer or the caller's memory).
struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::span<const std::byte> data;
};

struct ChunkIndex {
  std::uint64_t message_start_time_ns = 0;
  std::uint64_t message_end_time_ns = 0;
  std::uint64_t chunk_start_offset = 0;  ///< file offset of the Chunk record's opcode
  std::uint64_t chunk_length = 0;        ///< whole Chunk record, prefix included
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  ///< channel -> MessageIndex record offset
  std::uint64_t message_index_length = 0;  ///< all MessageIndex records after the chunk
  std::string compression;
  std::uint64_t compressed_size = 0;    ///< bytes of the chunk's records field
  std::uint64_t uncompressed_size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time_ns = 0;
  std::uint64_t message_end_time_ns = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

/// A named key/value record in the data section (e.g. the scenario a run was flown with).
struct MetadataRecord {
  std::string name;
  Metadata metadata;
};

/// Where a Metadata record is (summary section).
struct MetadataIndex {
  std::uint64_t offset = 0;  ///< file offset of the Metadata record's opcode
  std::uint64_t length = 0;  ///< whole record, prefix included
  std::string name;
};

/// A named blob in the data section (e.g. a file that belongs with the recording).
struct Attachment {
  std::uint64_t log_time_ns = 0;
  std::uint64_t create_time_ns = 0;
  std::string name;
  std::string media_type;
  std::vector<std::byte> data;
};

/// Where an Attachment record is (summary section).
struct AttachmentIndex {
  std::uint64_t offset = 0;  ///< file offset of the Attachment record's opcode
  std::uint64_t length = 0;  ///< whole record, prefix included
  std::uint64_t log_time_ns = 0;
  std::uint64_t create_time_ns = 0;
  std::uint64_t data_size = 0;
  std::string name;
  std::string media_type;
};

struct SummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

}  // namespace tf::mcap
