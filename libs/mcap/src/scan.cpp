#include "scan.hpp"

#include <algorithm>

#include "byte_io.hpp"
#include "record_codec.hpp"
#include "tf/mcap/crc32.hpp"

namespace tf::mcap::detail {
namespace {

std::string hex32(std::uint32_t v) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", v);
  return text;
}

class Scanner {
 public:
  Scanner(const FileSource& file, ScanMode mode, const ScanCallbacks& callbacks)
      : file_(file), mode_(mode), callbacks_(callbacks) {}

  ScanResult run() {
    file_.expect_magic(0, "opening");
    std::vector<std::byte> magic;
    file_.read(0, kMagic.size(), magic, "magic");
    result_.computed_data_crc = crc32(magic);
    std::uint64_t offset = kMagic.size();
    result_.end_of_good_records = offset;
    bool first = true;
    try {
      while (true) {
        if (offset == file_.size()) {
          throw FormatError(file_.name(), offset,
                            "truncated: the file ends at a record boundary without DataEnd, summary and footer (the "
                            "writer did not finish; `trustfly log recover` rebuilds them from the complete chunks)");
        }
        file_.read(offset, kRecordPrefixBytes, prefix_, "a record's opcode and length");
        const auto opcode = static_cast<std::uint8_t>(prefix_[0]);
        std::uint64_t length = 0;
        for (int i = 0; i < 8; ++i) length |= static_cast<std::uint64_t>(prefix_[1 + static_cast<std::size_t>(i)]) << (8 * i);
        const std::string what = opcode_name(opcode) + " record";
        if (first && opcode != static_cast<std::uint8_t>(Opcode::kHeader))
          throw FormatError(file_.name(), offset, "expected a Header record after the magic, found " + what);
        first = false;
        if (length > file_.size() - offset - kRecordPrefixBytes) {
          throw FormatError(file_.name(), offset,
                            "truncated: " + what + " declares " + std::to_string(length) +
                                " bytes of content but the file ends " +
                                std::to_string(file_.size() - offset - kRecordPrefixBytes) + " bytes after its prefix");
        }
        file_.read(offset + kRecordPrefixBytes, length, content_, what + " content");
        if (static_cast<Opcode>(opcode) == Opcode::kDataEnd) {
          ByteCursor c(content_, offset + kRecordPrefixBytes, file_.name(), "DataEnd");
          result_.stored_data_crc = parse_data_end(c);
          result_.data_end_offset = offset;
          result_.end_of_good_records = offset + kRecordPrefixBytes + length;
          return result_;
        }
        record(opcode, offset, offset + kRecordPrefixBytes);
        result_.computed_data_crc = crc32_update(result_.computed_data_crc, prefix_);
        result_.computed_data_crc = crc32_update(result_.computed_data_crc, content_);
        offset += kRecordPrefixBytes + length;
        result_.end_of_good_records = offset;
      }
    } catch (const FormatError& e) {
      if (mode_ == ScanMode::kStrict) throw;
      result_.stopped = e;
    }
    return result_;
  }

 private:
  void record(std::uint8_t opcode, std::uint64_t record_offset, std::uint64_t content_offset) {
    ByteCursor c(content_, content_offset, file_.name(), opcode_name(opcode));
    switch (static_cast<Opcode>(opcode)) {
      case Opcode::kHeader:
        result_.header = parse_header(c);
        break;
      case Opcode::kFooter:
        throw FormatError(file_.name(), record_offset, "Footer record before DataEnd");
      case Opcode::kSchema:
        add_schema(parse_schema(c), record_offset);
        break;
      case Opcode::kChannel:
        add_channel(parse_channel(c), record_offset);
        break;
      case Opcode::kMessage: {
        const MessageView m = parse_message(c);
        check_channel(m, record_offset);
        count(m);
        if (callbacks_.on_messages) callbacks_.on_messages(std::span<const MessageView>(&m, 1));
        break;
      }
      case Opcode::kChunk:
        chunk(c, record_offset);
        break;
      case Opcode::kMessageIndex:
        message_index(c, record_offset);
        break;
      case Opcode::kMetadata: {
        const MetadataRecord m = parse_metadata(c);
        ++result_.metadata_count;
        if (callbacks_.on_metadata) callbacks_.on_metadata(m);
        break;
      }
      case Opcode::kAttachment: {
        const Attachment a = parse_attachment(c);
        ++result_.attachment_count;
        if (callbacks_.on_attachment) callbacks_.on_attachment(a);
        break;
      }
      default:
        break;  // summary-only records carry no data
    }
  }

  void add_schema(Schema s, std::uint64_t at) {
    if (s.id == 0) throw FormatError(file_.name(), at, "Schema record with the reserved id 0");
    if (!result_.schemas.count(s.id)) {
      if (callbacks_.on_schema) callbacks_.on_schema(s);
      result_.schemas.emplace(s.id, std::move(s));
    }
  }

  void add_channel(Channel ch, std::uint64_t at) {
    if (ch.schema_id != 0 && !result_.schemas.count(ch.schema_id))
      throw FormatError(file_.name(), at,
                        "Channel '" + ch.topic + "' refers to schema " + std::to_string(ch.schema_id) +
                            ", which no Schema record before it defines");
    if (!result_.channels.count(ch.id)) {
      if (callbacks_.on_channel) callbacks_.on_channel(ch);
      result_.channels.emplace(ch.id, std::move(ch));
    }
  }

  void check_channel(const MessageView& m, std::uint64_t at) const {
    if (!result_.channels.count(m.channel_id))
      throw FormatError(file_.name(), at,
                        "Message refers to channel " + std::to_string(m.channel_id) +
                            ", which no Channel record before it defines");
  }

  void count(const MessageView& m) {
    if (result_.message_count == 0) result_.message_start_time_ns = result_.message_end_time_ns = m.log_time_ns;
    result_.message_start_time_ns = std::min(result_.message_start_time_ns, m.log_time_ns);
    result_.message_end_time_ns = std::max(result_.message_end_time_ns, m.log_time_ns);
    ++result_.message_count;
    ++result_.channel_message_counts[m.channel_id];
  }

  void chunk(ByteCursor& c, std::uint64_t at) {
    const ChunkHeader h = parse_chunk(c);
    if (!h.compression.empty())
      throw FormatError(file_.name(), at, "Chunk compression '" + h.compression + "' is not supported (only \"\")");
    if (h.uncompressed_size != h.records.size())
      throw FormatError(file_.name(), at,
                        "Chunk uncompressed_size " + std::to_string(h.uncompressed_size) + " differs from its " +
                            std::to_string(h.records.size()) + " bytes of records");
    last_chunk_messages_.clear();
    if (h.uncompressed_crc != 0) {
      const std::uint32_t crc = crc32(h.records);
      if (crc != h.uncompressed_crc) {
        const std::string problem = "corrupted: Chunk CRC " + hex32(crc) + " differs from the stored " +
                                    hex32(h.uncompressed_crc);
        if (mode_ == ScanMode::kStrict) throw FormatError(file_.name(), at, problem);
        ++result_.corrupt_chunks;
        return;
      }
    }
    // Parse the whole chunk before handing out any of it.
    std::vector<MessageView> messages;
    ByteCursor records = c.nested(h.records, "Chunk records");
    while (!records.at_end()) {
      const std::uint64_t record_at = records.offset();
      const std::uint64_t relative = record_at - h.records_offset;
      const std::uint8_t opcode = records.u8("opcode");
      const std::uint64_t length = records.u64("length");
      ByteCursor inner = records.nested(records.take(length, opcode_name(opcode) + " record in chunk"),
                                        opcode_name(opcode));
      switch (static_cast<Opcode>(opcode)) {
        case Opcode::kSchema: add_schema(parse_schema(inner), record_at); break;
        case Opcode::kChannel: add_channel(parse_channel(inner), record_at); break;
        case Opcode::kMessage: {
          const MessageView m = parse_message(inner);
          check_channel(m, record_at);
          messages.push_back(m);
          last_chunk_messages_[m.channel_id].emplace_back(m.log_time_ns, relative);
          break;
        }
        default:
          throw FormatError(file_.name(), record_at, opcode_name(opcode) + " record inside a Chunk");
      }
    }
    for (const auto& m : messages) count(m);
    result_.chunks.emplace(at, kRecordPrefixBytes + content_.size());
    if (callbacks_.on_messages) callbacks_.on_messages(messages);
  }

  void message_index(ByteCursor& c, std::uint64_t at) {
    MessageIndexRecord r = parse_message_index(c);
    result_.message_indexes.emplace(at, r.channel_id);
    if (mode_ != ScanMode::kStrict) return;
    auto expected = last_chunk_messages_[r.channel_id];
    std::stable_sort(expected.begin(), expected.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    auto got = r.entries;
    std::stable_sort(got.begin(), got.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (expected != got)
      throw FormatError(file_.name(), at,
                        "MessageIndex of channel " + std::to_string(r.channel_id) + " lists " +
                            std::to_string(got.size()) + " messages that do not match the " +
                            std::to_string(expected.size()) + " of that channel in the preceding chunk");
  }

  const FileSource& file_;
  ScanMode mode_;
  const ScanCallbacks& callbacks_;
  ScanResult result_;
  std::vector<std::byte> prefix_;
  std::vector<std::byte> content_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> last_chunk_messages_;
};

}  // namespace

ScanResult scan_data_section(const FileSource& file, ScanMode mode, const ScanCallbacks& callbacks) {
  return Scanner(file, mode, callbacks).run();
}

}  // namespace tf::mcap::detail
