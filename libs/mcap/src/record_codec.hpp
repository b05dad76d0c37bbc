#pragma once
// Encoding (whole records, prefix included) and decoding (record content) of each MCAP
// record type. Internal; both directions follow the one field list per record in
// record_fields.hpp (the spec's order).
#include "byte_io.hpp"
#include "record_fields.hpp"
#include "tf/mcap/records.hpp"

namespace tf::mcap::detail {

void encode(ByteWriter& w, const Header& r);
void encode(ByteWriter& w, const Footer& r);
void encode(ByteWriter& w, const Schema& r);
void encode(ByteWriter& w, const Channel& r);
void encode(ByteWriter& w, const MessageView& r);
void encode(ByteWriter& w, const ChunkIndex& r);
void encode(ByteWriter& w, const Statistics& r);
void encode(ByteWriter& w, const SummaryOffset& r);
void encode(ByteWriter& w, const MetadataRecord& r);
void encode(ByteWriter& w, const MetadataIndex& r);
/// Attachment: log time, create time, name, media type, data (uint64 length), CRC of the
/// preceding fields.
void encode(ByteWriter& w, const Attachment& r);
void encode(ByteWriter& w, const AttachmentIndex& r);
void encode_data_end(ByteWriter& w, std::uint32_t data_section_crc);
/// A MessageIndex record: (log time, offset in the chunk's records) per message.
void encode_message_index(ByteWriter& w, std::uint16_t channel_id,
                          std::span<const std::pair<std::uint64_t, std::uint64_t>> entries);

/// The fixed part of a Chunk before its records, decoded.
struct ChunkHeader {
  std::uint64_t message_start_time_ns = 0;
  std::uint64_t message_end_time_ns = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;
  std::span<const std::byte> records;
  std::uint64_t records_offset = 0;  ///< file offset of records[0]
};

Header parse_header(ByteCursor& c);
Footer parse_footer(ByteCursor& c);
Schema parse_schema(ByteCursor& c);
Channel parse_channel(ByteCursor& c);
MessageView parse_message(ByteCursor& c);
ChunkHeader parse_chunk(ByteCursor& c);
ChunkIndex parse_chunk_index(ByteCursor& c);
Statistics parse_statistics(ByteCursor& c);
SummaryOffset parse_summary_offset(ByteCursor& c);
MetadataRecord parse_metadata(ByteCursor& c);
MetadataIndex parse_metadata_index(ByteCursor& c);
/// Checks the record's CRC (when not 0); a mismatch is a FormatError naming the attachment.
Attachment parse_attachment(ByteCursor& c);
AttachmentIndex parse_attachment_index(ByteCursor& c);
std::uint32_t parse_data_end(ByteCursor& c);
MessageIndexRecord parse_message_index(ByteCursor& c);

}  // namespace tf::mcap::detail
