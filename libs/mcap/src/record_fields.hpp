#pragma once
// Each MCAP record's content fields in the spec's order (https://mcap.dev/spec), written
// once for both directions: `io` is record_codec.cpp's Encoder (it reads the fields of a
// const record and writes them) or its Decoder (it reads them from a record's bytes and
// assigns them). The names are the spec's field names, which the decoder's errors quote.
// Internal.
//
// The calls an `io` answers: u8/u16/u32/u64(field, name), string(field, name),
// bytes32(field, name) and bytes64(field, name) (uint32/uint64 length + bytes),
// rest(field, name) (the bytes up to the record's end), entries(container, EntryNames)
// (a uint32-length-prefixed map or array of key/value pairs).
#include <concepts>
#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "tf/mcap/records.hpp"

namespace tf::mcap::detail {

/// `R` is `Record` or `const Record`: one field list serves the encoder and the decoder.
template <class R, class Record>
concept RecordOf = std::same_as<std::remove_const_t<R>, Record>;

/// The names of a map or array field: the field, the context its decoding errors name,
/// and its key and value.
struct EntryNames {
  std::string_view field;
  std::string_view context;
  std::string_view key;
  std::string_view value;
};

/// A MessageIndex record as the writer has it (entries in its memory).
struct MessageIndexView {
  std::uint16_t channel_id = 0;
  std::span<const std::pair<std::uint64_t, std::uint64_t>> entries;  ///< (log time, offset in the chunk)
};
/// A MessageIndex record decoded.
struct MessageIndexRecord {
  std::uint16_t channel_id = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> entries;
};

template <class Io>
void fields(Io& io, RecordOf<Header> auto& r) {
  io.string(r.profile, "profile");
  io.string(r.library, "library");
}

template <class Io>
void fields(Io& io, RecordOf<Footer> auto& r) {
  io.u64(r.summary_start, "summary_start");
  io.u64(r.summary_offset_start, "summary_offset_start");
  io.u32(r.summary_crc, "summary_crc");
}

template <class Io>
void fields(Io& io, RecordOf<Schema> auto& r) {
  io.u16(r.id, "id");
  io.string(r.name, "name");
  io.string(r.encoding, "encoding");
  io.bytes32(r.data, "data");
}

template <class Io>
void fields(Io& io, RecordOf<Channel> auto& r) {
  io.u16(r.id, "id");
  io.u16(r.schema_id, "schema_id");
  io.string(r.topic, "topic");
  io.string(r.message_encoding, "message_encoding");
  io.entries(r.metadata, EntryNames{"metadata", "Channel metadata", "key", "value"});
}

template <class Io>
void fields(Io& io, RecordOf<MessageView> auto& r) {
  io.u16(r.channel_id, "channel_id");
  io.u32(r.sequence, "sequence");
  io.u64(r.log_time_ns, "log_time");
  io.u64(r.publish_time_ns, "publish_time");
  io.rest(r.data, "data");
}

template <class Io>
void fields(Io& io, RecordOf<ChunkIndex> auto& r) {
  io.u64(r.message_start_time_ns, "message_start_time");
  io.u64(r.message_end_time_ns, "message_end_time");
  io.u64(r.chunk_start_offset, "chunk_start_offset");
  io.u64(r.chunk_length, "chunk_length");
  io.entries(r.message_index_offsets,
             EntryNames{"message_index_offsets", "ChunkIndex message_index_offsets", "channel_id", "offset"});
  io.u64(r.message_index_length, "message_index_length");
  io.string(r.compression, "compression");
  io.u64(r.compressed_size, "compressed_size");
  io.u64(r.uncompressed_size, "uncompressed_size");
}

template <class Io>
void fields(Io& io, RecordOf<Statistics> auto& r) {
  io.u64(r.message_count, "message_count");
  io.u16(r.schema_count, "schema_count");
  io.u32(r.channel_count, "channel_count");
  io.u32(r.attachment_count, "attachment_count");
  io.u32(r.metadata_count, "metadata_count");
  io.u32(r.chunk_count, "chunk_count");
  io.u64(r.message_start_time_ns, "message_start_time");
  io.u64(r.message_end_time_ns, "message_end_time");
  io.entries(r.channel_message_counts,
             EntryNames{"channel_message_counts", "Statistics channel_message_counts", "channel_id", "count"});
}

template <class Io>
void fields(Io& io, RecordOf<SummaryOffset> auto& r) {
  io.u8(r.group_opcode, "group_opcode");
  io.u64(r.group_start, "group_start");
  io.u64(r.group_length, "group_length");
}

template <class Io>
void fields(Io& io, RecordOf<MetadataRecord> auto& r) {
  io.string(r.name, "name");
  io.entries(r.metadata, EntryNames{"metadata", "Metadata metadata", "key", "value"});
}

template <class Io>
void fields(Io& io, RecordOf<MetadataIndex> auto& r) {
  io.u64(r.offset, "offset");
  io.u64(r.length, "length");
  io.string(r.name, "name");
}

/// The fields the Attachment's CRC covers; the CRC (uint32) follows them.
template <class Io>
void fields(Io& io, RecordOf<Attachment> auto& r) {
  io.u64(r.log_time_ns, "log_time");
  io.u64(r.create_time_ns, "create_time");
  io.string(r.name, "name");
  io.string(r.media_type, "media_type");
  io.bytes64(r.data, "data");
}

template <class Io>
void fields(Io& io, RecordOf<AttachmentIndex> auto& r) {
  io.u64(r.offset, "offset");
  io.u64(r.length, "length");
  io.u64(r.log_time_ns, "log_time");
  io.u64(r.create_time_ns, "create_time");
  io.u64(r.data_size, "data_size");
  io.string(r.name, "name");
  io.string(r.media_type, "media_type");
}

template <class Io, class R>
  requires RecordOf<R, MessageIndexRecord> || std::same_as<R, const MessageIndexView>
void fields(Io& io, R& r) {
  io.u16(r.channel_id, "channel_id");
  io.entries(r.entries, EntryNames{"records", "MessageIndex records", "log_time", "offset"});
}

}  // namespace tf::mcap::detail
