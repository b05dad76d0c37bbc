#include "record_codec.hpp"

#include "tf/mcap/crc32.hpp"

#include <cstdio>
#include <type_traits>
#include <utility>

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

// Writes the fields of a record (record_fields.hpp); the names are for the decoder only.
class Encoder {
 public:
  explicit Encoder(ByteWriter& w) : w_(w) {}
  void u8(std::uint8_t v, std::string_view) { w_.u8(v); }
  void u16(std::uint16_t v, std::string_view) { w_.u16(v); }
  void u32(std::uint32_t v, std::string_view) { w_.u32(v); }
  void u64(std::uint64_t v, std::string_view) { w_.u64(v); }
  void string(std::string_view v, std::string_view) { w_.string(v); }
  void bytes32(std::span<const std::byte> v, std::string_view) { w_.bytes32(v); }
  void bytes64(std::span<const std::byte> v, std::string_view) {
    w_.u64(v.size());
    w_.raw(v);
  }
  void rest(std::span<const std::byte> v, std::string_view) { w_.raw(v); }
  template <class Entries>
  void entries(const Entries& items, const EntryNames&) {
    const auto at = w_.begin_length32();
    for (const auto& [key, value] : items) {
      put(key);
      put(value);
    }
    w_.end_length32(at);
  }

 private:
  void put(std::string_view v) { w_.string(v); }
  void put(std::uint16_t v) { w_.u16(v); }
  void put(std::uint64_t v) { w_.u64(v); }
  ByteWriter& w_;
};

// Reads the fields of a record (record_fields.hpp) from a cursor over its content; every
// overrun is the cursor's FormatError naming the field.
class Decoder {
 public:
  explicit Decoder(ByteCursor& c) : c_(c) {}
  void u8(std::uint8_t& v, std::string_view name) { v = c_.u8(name); }
  void u16(std::uint16_t& v, std::string_view name) { v = c_.u16(name); }
  void u32(std::uint32_t& v, std::string_view name) { v = c_.u32(name); }
  void u64(std::uint64_t& v, std::string_view name) { v = c_.u64(name); }
  void string(std::string& v, std::string_view name) { v = c_.string(name); }
  void bytes32(std::vector<std::byte>& v, std::string_view name) {
    const auto data = c_.bytes32(name);
    v.assign(data.begin(), data.end());
  }
  void bytes64(std::vector<std::byte>& v, std::string_view name) {
    const auto data = c_.bytes64(name);
    v.assign(data.begin(), data.end());
  }
  void rest(std::span<const std::byte>& v, std::string_view) { v = c_.rest(); }
  // A map: a repeated key keeps its last value.
  template <class K, class V>
  void entries(std::map<K, V>& items, const EntryNames& names) {
    ByteCursor in = c_.nested(c_.bytes32(names.field), std::string(names.context));
    while (!in.at_end()) {
      K key = get<K>(in, names.key);  // the key is read before the value
      items[std::move(key)] = get<V>(in, names.value);
    }
  }
  // An array of pairs, in file order.
  template <class K, class V>
  void entries(std::vector<std::pair<K, V>>& items, const EntryNames& names) {
    ByteCursor in = c_.nested(c_.bytes32(names.field), std::string(names.context));
    while (!in.at_end()) {
      K key = get<K>(in, names.key);
      items.emplace_back(std::move(key), get<V>(in, names.value));
    }
  }

 private:
  template <class T>
  static T get(ByteCursor& in, std::string_view name) {
    if constexpr (std::is_same_v<T, std::string>) {
      return in.string(name);
    } else if constexpr (std::is_same_v<T, std::uint16_t>) {
      return in.u16(name);
    } else {
      static_assert(std::is_same_v<T, std::uint64_t>, "map keys and values are string, uint16 or uint64");
      return in.u64(name);
    }
  }
  ByteCursor& c_;
};

template <class Record>
void encode_record(ByteWriter& w, Opcode opcode, const Record& r) {
  const auto at = w.begin_record(op(opcode));
  Encoder e(w);
  fields(e, r);
  w.end_record(at);
}

template <class Record>
Record decode_record(ByteCursor& c) {
  Record r;
  Decoder d(c);
  fields(d, r);
  return r;
}

}  // namespace

void encode(ByteWriter& w, const Header& r) { encode_record(w, Opcode::kHeader, r); }
void encode(ByteWriter& w, const Footer& r) { encode_record(w, Opcode::kFooter, r); }
void encode(ByteWriter& w, const Schema& r) { encode_record(w, Opcode::kSchema, r); }
void encode(ByteWriter& w, const Channel& r) { encode_record(w, Opcode::kChannel, r); }
void encode(ByteWriter& w, const MessageView& r) { encode_record(w, Opcode::kMessage, r); }
void encode(ByteWriter& w, const ChunkIndex& r) { encode_record(w, Opcode::kChunkIndex, r); }
void encode(ByteWriter& w, const Statistics& r) { encode_record(w, Opcode::kStatistics, r); }
void encode(ByteWriter& w, const SummaryOffset& r) { encode_record(w, Opcode::kSummaryOffset, r); }
void encode(ByteWriter& w, const MetadataRecord& r) { encode_record(w, Opcode::kMetadata, r); }
void encode(ByteWriter& w, const MetadataIndex& r) { encode_record(w, Opcode::kMetadataIndex, r); }
void encode(ByteWriter& w, const AttachmentIndex& r) { encode_record(w, Opcode::kAttachmentIndex, r); }

void encode(ByteWriter& w, const Attachment& r) {
  const auto at = w.begin_record(op(Opcode::kAttachment));
  const std::size_t fields_at = w.size();
  Encoder e(w);
  fields(e, r);
  w.u32(crc32(w.since(fields_at)));
  w.end_record(at);
}

void encode_data_end(ByteWriter& w, std::uint32_t data_section_crc) {
  const auto at = w.begin_record(op(Opcode::kDataEnd));
  w.u32(data_section_crc);
  w.end_record(at);
}

void encode_message_index(ByteWriter& w, std::uint16_t channel_id,
                          std::span<const std::pair<std::uint64_t, std::uint64_t>> entries) {
  encode_record(w, Opcode::kMessageIndex, MessageIndexView{channel_id, entries});
}

Header parse_header(ByteCursor& c) { return decode_record<Header>(c); }
Footer parse_footer(ByteCursor& c) { return decode_record<Footer>(c); }
Schema parse_schema(ByteCursor& c) { return decode_record<Schema>(c); }
Channel parse_channel(ByteCursor& c) { return decode_record<Channel>(c); }
MessageView parse_message(ByteCursor& c) { return decode_record<MessageView>(c); }
ChunkIndex parse_chunk_index(ByteCursor& c) { return decode_record<ChunkIndex>(c); }
Statistics parse_statistics(ByteCursor& c) { return decode_record<Statistics>(c); }
SummaryOffset parse_summary_offset(ByteCursor& c) { return decode_record<SummaryOffset>(c); }
MetadataRecord parse_metadata(ByteCursor& c) { return decode_record<MetadataRecord>(c); }
MetadataIndex parse_metadata_index(ByteCursor& c) { return decode_record<MetadataIndex>(c); }
AttachmentIndex parse_attachment_index(ByteCursor& c) { return decode_record<AttachmentIndex>(c); }
MessageIndexRecord parse_message_index(ByteCursor& c) { return decode_record<MessageIndexRecord>(c); }

// The Chunk is written by the writer as it streams (writer.cpp): decoding only here.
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

Attachment parse_attachment(ByteCursor& c) {
  const std::uint64_t at = c.offset();
  Attachment r = decode_record<Attachment>(c);
  const std::uint32_t stored = c.u32("crc");
  if (stored != 0) {
    // The CRC covers log_time through data: recompute it from the decoded fields.
    std::vector<std::byte> bytes;
    ByteWriter w(bytes);
    Encoder e(w);
    fields(e, std::as_const(r));
    if (crc32(bytes) != stored) c.fail_at(at, "corrupted: Attachment '" + r.name + "' CRC differs from the stored one");
  }
  return r;
}

std::uint32_t parse_data_end(ByteCursor& c) { return c.u32("data_section_crc"); }

}  // namespace detail
}  // namespace tf::mcap
