#include "record_codec.hpp"

#include "tf/mcap/crc32.hpp"

#include <cstdio>

namespace tf::mcap {

std::string opcode_name(std::uint8_t opcode) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::kHeader: return "Header";
    case Opcode::kFooter: return "Footer";
    case Opcode::kSchema: return "Schema";
    case Opcode::kChannel: return "Channel";
    case Opcode::kMessage: return "Message";
    case Opcode::kChunk: return "Chunk";
    case Opcode::kMessageIndex: return "MessageIndex";
    case Opcode::kChunkIndex: return "ChunkIndex";
    case Opcode::kAttachment: return "Attachment";
    case Opcode::kAttachmentIndex: return "AttachmentIndex";
    case Opcode::kStatistics: return "Statistics";
    case Opcode::kMetadata: return "Metadata";
    case Opcode::kMetadataIndex: return "MetadataIndex";
    case Opcode::kSummaryOffset: return "SummaryOffset";
    case Opcode::kDataEnd: return "DataEnd";
  }
  char text[32];
  std::snprintf(text, sizeof text, "unknown opcode 0x%02x", opcode);
  return text;
}

namespace detail {
namespace {
constexpr auto op(Opcode o) { return static_cast<std::uint8_t>(o); }
}  // namespace

void encode(ByteWriter& w, const Header& r) {
  const auto at = w.begin_record(op(Opcode::kHeader));
  w.string(r.profile);
  w.string(r.library);
  w.end_record(at);
}

void encode(ByteWriter& w, const Footer& r) {
  const auto at = w.begin_record(op(Opcode::kFooter));
  w.u64(r.summary_start);
  w.u64(r.summary_offset_start);
  w.u32(r.summary_crc);
  w.end_record(at);
}

void encode(ByteWriter& w, const Schema& r) {
  const auto at = w.begin_record(op(Opcode::kSchema));
  w.u16(r.id);
  w.string(r.name);
  w.string(r.encoding);
  w.bytes32(r.data);
  w.end_record(at);
}

void encode(ByteWriter& w, const Channel& r) {
  const auto at = w.begin_record(op(Opcode::kChannel));
  w.u16(r.id);
  w.u16(r.schema_id);
  w.string(r.topic);
  w.string(r.message_encoding);
  const auto map_at = w.begin_length32();
  for (const auto& [key, value] : r.metadata) {
    w.string(key);
    w.string(value);
  }
  w.end_length32(map_at);
  w.end_record(at);
}

void encode(ByteWriter& w, const MessageView& r) {
  const auto at = w.begin_record(op(Opcode::kMessage));
  w.u16(r.channel_id);
  w.u32(r.sequence);
  w.u64(r.log_time_ns);
  w.u64(r.publish_time_ns);
  w.raw(r.data);
  w.end_record(at);
}

void encode(ByteWriter& w, const ChunkIndex& r) {
  const auto at = w.begin_record(op(Opcode::kChunkIndex));
  w.u64(r.message_start_time_ns);
  w.u64(r.message_end_time_ns);
  w.u64(r.chunk_start_offset);
  w.u64(r.chunk_length);
  const auto map_at = w.begin_length32();
  for (const auto& [channel, offset] : r.message_index_offsets) {
    w.u16(channel);
    w.u64(offset);
  }
  w.end_length32(map_at);
  w.u64(r.message_index_length);
  w.string(r.compression);
  w.u64(r.compressed_size);
  w.u64(r.uncompressed_size);
  w.end_record(at);
}

void encode(ByteWriter& w, const Statistics& r) {
  const auto at = w.begin_record(op(Opcode::kStatistics));
  w.u64(r.message_count);
  w.u16(r.schema_count);
  w.u32(r.channel_count);
  w.u32(r.attachment_count);
  w.u32(r.metadata_count);
  w.u32(r.chunk_count);
  w.u64(r.message_start_time_ns);
  w.u64(r.message_end_time_ns);
  const auto map_at = w.begin_length32();
  for (const auto& [channel, count] : r.channel_message_counts) {
    w.u16(channel);
    w.u64(count);
  }
  w.end_length32(map_at);
  w.end_record(at);
}

void encode(ByteWriter& w, const SummaryOffset& r) {
  const auto at = w.begin_record(op(Opcode::kSummaryOffset));
  w.u8(r.group_opcode);
  w.u64(r.group_start);
  w.u64(r.group_length);
  w.end_record(at);
}

void encode(ByteWriter& w, const MetadataRecord& r) {
  const auto at = w.begin_record(op(Opcode::kMetadata));
  w.string(r.name);
  const auto map_at = w.begin_length32();
  for (const auto& [key, value] : r.metadata) {
    w.string(key);
    w.string(value);
  }
  w.end_length32(map_at);
  w.end_record(at);
}

void encode(ByteWriter& w, const MetadataIndex& r) {
  const auto at = w.begin_record(op(Opcode::kMetadataIndex));
  w.u64(r.offset);
  w.u64(r.length);
  w.string(r.name);
  w.end_record(at);
}

void encode(ByteWriter& w, const Attachment& r) {
  const auto at = w.begin_record(op(Opcode::kAttachment));
  const std::size_t fields_at = w.size();
  w.u64(r.log_time_ns);
  w.u64(r.create_time_ns);
  w.string(r.name);
  w.string(r.media_type);
  w.u64(r.data.size());
  w.raw(r.data);
  w.u32(crc32(w.since(fields_at)));
  w.end_record(at);
}

void encode(ByteWriter& w, const AttachmentIndex& r) {
  const auto at = w.begin_record(op(Opcode::kAttachmentIndex));
  w.u64(r.offset);
  w.u64(r.length);
  w.u64(r.log_time_ns);
  w.u64(r.create_time_ns);
  w.u64(r.data_size);
  w.string(r.name);
  w.string(r.media_type);
  w.end_record(at);
}

void encode_data_end(ByteWriter& w, std::uint32_t data_section_crc) {
  const auto at = w.begin_record(op(Opcode::kDataEnd));
  w.u32(data_section_crc);
  w.end_record(at);
}

void encode_message_index(ByteWriter& w, std::uint16_t channel_id,
                          std::span<const std::pair<std::uint64_t, std::uint64_t>> entries) {
  const auto at = w.begin_record(op(Opcode::kMessageIndex));
  w.u16(channel_id);
  const auto array_at = w.begin_length32();
  for (const auto& [time, offset] : entries) {
    w.u64(time);
    w.u64(offset);
  }
  w.end_length32(array_at);
  w.end_record(at);
}

Header parse_header(ByteCursor& c) {
  Header r;
  r.profile = c.string("profile");
  r.library = c.string("library");
  return r;
}

Footer parse_footer(ByteCursor& c) {
  Footer r;
  r.summary_start = c.u64("summary_start");
  r.summary_offset_start = c.u64("summary_offset_start");
  r.summary_crc = c.u32("summary_crc");
  return r;
}

Schema parse_schema(ByteCursor& c) {
  Schema r;
  r.id = c.u16("id");
  r.name = c.string("name");
  r.encoding = c.string("encoding");
  const auto data = c.bytes32("data");
  r.data.assign(data.begin(), data.end());
  return r;
}

Channel parse_channel(ByteCursor& c) {
  Channel r;
  r.id = c.u16("id");
  r.schema_id = c.u16("schema_id");
  r.topic = c.string("topic");
  r.message_encoding = c.string("message_encoding");
  ByteCursor map = c.nested(c.bytes32("metadata"), "Channel metadata");
  while (!map.at_end()) {
    std::string key = map.string("key");
    r.metadata[std::move(key)] = map.string("value");
  }
  return r;
}

MessageView parse_message(ByteCursor& c) {
  MessageView r;
  r.channel_id = c.u16("channel_id");
  r.sequence = c.u32("sequence");
  r.log_time_ns = c.u64("log_time");
  r.publish_time_ns = c.u64("publish_time");
  r.data = c.rest();
  return r;
}

ChunkHeader parse_chunk(ByteCursor& c) {
  ChunkHeader r;
  r.message_start_time_ns = c.u64("message_start_time");
  r.message_end_time_ns = c.u64("message_end_time");
  r.uncompressed_size = c.u64("uncompressed_size");
  r.uncompressed_crc = c.u32("uncompressed_crc");
  r.compression = c.string("compression");
  const std::uint64_t records_at = c.offset() + 8;
  r.records = c.bytes64("records");
  r.records_offset = records_at;
  return r;
}

ChunkIndex parse_chunk_index(ByteCursor& c) {
  ChunkIndex r;
  r.message_start_time_ns = c.u64("message_start_time");
  r.message_end_time_ns = c.u64("message_end_time");
  r.chunk_start_offset = c.u64("chunk_start_offset");
  r.chunk_length = c.u64("chunk_length");
  ByteCursor map = c.nested(c.bytes32("message_index_offsets"), "ChunkIndex message_index_offsets");
  while (!map.at_end()) {
    const std::uint16_t channel = map.u16("channel_id");
    r.message_index_offsets[channel] = map.u64("offset");
  }
  r.message_index_length = c.u64("message_index_length");
  r.compression = c.string("compression");
  r.compressed_size = c.u64("compressed_size");
  r.uncompressed_size = c.u64("uncompressed_size");
  return r;
}

Statistics parse_statistics(ByteCursor& c) {
  Statistics r;
  r.message_count = c.u64("message_count");
  r.schema_count = c.u16("schema_count");
  r.channel_count = c.u32("channel_count");
  r.attachment_count = c.u32("attachment_count");
  r.metadata_count = c.u32("metadata_count");
  r.chunk_count = c.u32("chunk_count");
  r.message_start_time_ns = c.u64("message_start_time");
  r.message_end_time_ns = c.u64("message_end_time");
  ByteCursor map = c.nested(c.bytes32("channel_message_counts"), "Statistics channel_message_counts");
  while (!map.at_end()) {
    const std::uint16_t channel = map.u16("channel_id");
    r.channel_message_counts[channel] = map.u64("count");
  }
  return r;
}

SummaryOffset parse_summary_offset(ByteCursor& c) {
  SummaryOffset r;
  r.group_opcode = c.u8("group_opcode");
  r.group_start = c.u64("group_start");
  r.group_length = c.u64("group_length");
  return r;
}

MetadataRecord parse_metadata(ByteCursor& c) {
  MetadataRecord r;
  r.name = c.string("name");
  ByteCursor map = c.nested(c.bytes32("metadata"), "Metadata metadata");
  while (!map.at_end()) {
    std::string key = map.string("key");
    r.metadata[std::move(key)] = map.string("value");
  }
  return r;
}

Attachment parse_attachment(ByteCursor& c) {
  Attachment r;
  const std::uint64_t at = c.offset();
  r.log_time_ns = c.u64("log_time");
  r.create_time_ns = c.u64("create_time");
  r.name = c.string("name");
  r.media_type = c.string("media_type");
  const auto data = c.bytes64("data");
  r.data.assign(data.begin(), data.end());
  const std::uint32_t stored = c.u32("crc");
  if (stored != 0) {
    // The CRC covers log_time through data: recompute it from the decoded fields.
    std::vector<std::byte> fields;
    ByteWriter w(fields);
    w.u64(r.log_time_ns);
    w.u64(r.create_time_ns);
    w.string(r.name);
    w.string(r.media_type);
    w.u64(r.data.size());
    w.raw(r.data);
    if (crc32(fields) != stored)
      c.fail_at(at, "corrupted: Attachment '" + r.name + "' CRC differs from the stored one");
  }
  return r;
}

AttachmentIndex parse_attachment_index(ByteCursor& c) {
  AttachmentIndex r;
  r.offset = c.u64("offset");
  r.length = c.u64("length");
  r.log_time_ns = c.u64("log_time");
  r.create_time_ns = c.u64("create_time");
  r.data_size = c.u64("data_size");
  r.name = c.string("name");
  r.media_type = c.string("media_type");
  return r;
}

MetadataIndex parse_metadata_index(ByteCursor& c) {
  MetadataIndex r;
  r.offset = c.u64("offset");
  r.length = c.u64("length");
  r.name = c.string("name");
  return r;
}

std::uint32_t parse_data_end(ByteCursor& c) { return c.u32("data_section_crc"); }

MessageIndexRecord parse_message_index(ByteCursor& c) {
  MessageIndexRecord r;
  r.channel_id = c.u16("channel_id");
  ByteCursor array = c.nested(c.bytes32("records"), "MessageIndex records");
  while (!array.at_end()) {
    const std::uint64_t time = array.u64("log_time");
    r.entries.emplace_back(time, array.u64("offset"));
  }
  return r;
}

}  // namespace detail
}  // namespace tf::mcap
