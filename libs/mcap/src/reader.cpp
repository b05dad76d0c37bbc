#include "tf/mcap/reader.hpp"

#include <algorithm>

#include "byte_io.hpp"
#include "file_source.hpp"
#include "record_codec.hpp"
#include "scan.hpp"
#include "tf/mcap/crc32.hpp"

namespace tf::mcap {
namespace {

using detail::ByteCursor;
using detail::FileSource;

std::string hex32(std::uint32_t v) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", v);
  return text;
}

std::uint64_t le64(std::span<const std::byte> b) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(b[i]) << (8 * i);
  return v;
}

// The record an index entry points to (`length` bytes at `offset`, prefix included),
// read into `bytes`, and a cursor over its content. A record of another opcode or length
// there is a FormatError at `offset`: "<index> points to a <found> record, not <expected>
// of <length> bytes". `bytes` must outlive the cursor.
ByteCursor read_indexed_record(const FileSource& f, std::uint64_t offset, std::uint64_t length, Opcode opcode,
                               const std::string& index, const std::string& expected, std::vector<std::byte>& bytes) {
  const std::string name = opcode_name(static_cast<std::uint8_t>(opcode));
  f.read(offset, length, bytes, name + " record");
  if (static_cast<std::uint8_t>(bytes[0]) != static_cast<std::uint8_t>(opcode) ||
      le64(std::span<const std::byte>(bytes).subspan(1, 8)) + kRecordPrefixBytes != length)
    throw FormatError(f.name(), offset,
                      index + " points to a " + opcode_name(static_cast<std::uint8_t>(bytes[0])) + " record, not " +
                          expected + " of " + std::to_string(length) + " bytes");
  return ByteCursor(std::span<const std::byte>(bytes).subspan(kRecordPrefixBytes), offset + kRecordPrefixBytes,
                    f.name(), name);
}

// The named records (Metadata, Attachment) of a summary's index entries, each checked to
// carry the name its index gives.
template <class Record, class Index>
std::vector<Record> read_named_records(const FileSource& f, const std::vector<Index>& indexes, Opcode opcode,
                                       const std::string& index_kind, const std::string& expected,
                                       Record (*parse)(ByteCursor&)) {
  std::vector<Record> out;
  std::vector<std::byte> bytes;
  for (const auto& ix : indexes) {
    ByteCursor c =
        read_indexed_record(f, ix.offset, ix.length, opcode, index_kind + " '" + ix.name + "'", expected, bytes);
    Record record = parse(c);
    if (record.name != ix.name)
      throw FormatError(f.name(), ix.offset,
                        opcode_name(static_cast<std::uint8_t>(opcode)) + " record is named '" + record.name +
                            "' but its index says '" + ix.name + "'");
    out.push_back(std::move(record));
  }
  return out;
}

}  // namespace

Reader::Reader(const std::filesystem::path& path) : file_(std::make_unique<FileSource>(path)) { read_summary(); }

Reader::~Reader() = default;

void Reader::read_summary() {
  const FileSource& f = *file_;
  f.expect_magic(0, "opening");
  summary_.file_size = f.size();
  const std::uint64_t min_size = 2 * kMagic.size() + kFooterRecordBytes;
  if (f.size() < min_size) {
    throw FormatError(f.name(), f.size(),
                      "truncated: the file is " + std::to_string(f.size()) + " bytes, shorter than the " +
                          std::to_string(min_size) + " bytes of magic, footer and magic");
  }
  const std::uint64_t footer_at = f.size() - kMagic.size() - kFooterRecordBytes;
  f.expect_magic(f.size() - kMagic.size(), "closing");

  std::vector<std::byte> bytes;
  f.read(footer_at, kFooterRecordBytes, bytes, "Footer record");
  if (static_cast<std::uint8_t>(bytes[0]) != static_cast<std::uint8_t>(Opcode::kFooter) ||
      le64(std::span<const std::byte>(bytes).subspan(1, 8)) != kFooterContentBytes) {
    throw FormatError(f.name(), footer_at,
                      "expected the Footer record (opcode 0x02, length 20) before the closing magic, found " +
                          opcode_name(static_cast<std::uint8_t>(bytes[0])));
  }
  {
    ByteCursor c(std::span<const std::byte>(bytes).subspan(kRecordPrefixBytes), footer_at + kRecordPrefixBytes,
                 f.name(), "Footer");
    summary_.footer = detail::parse_footer(c);
  }
  const Footer& footer = summary_.footer;

  // Header, right after the opening magic.
  std::vector<std::byte> prefix;
  f.read(kMagic.size(), kRecordPrefixBytes, prefix, "Header record prefix");
  if (static_cast<std::uint8_t>(prefix[0]) != static_cast<std::uint8_t>(Opcode::kHeader))
    throw FormatError(f.name(), kMagic.size(),
                      "expected a Header record after the magic, found " + opcode_name(static_cast<std::uint8_t>(prefix[0])));
  {
    const std::uint64_t length = le64(std::span<const std::byte>(prefix).subspan(1, 8));
    std::vector<std::byte> content;
    f.read(kMagic.size() + kRecordPrefixBytes, length, content, "Header record content");
    ByteCursor c(content, kMagic.size() + kRecordPrefixBytes, f.name(), "Header");
    summary_.header = detail::parse_header(c);
  }

  if (footer.summary_start == 0) {
    throw FormatError(f.name(), footer_at,
                      "the file is not indexed (footer summary_start is 0); `trustfly log recover` writes an indexed copy");
  }
  if (footer.summary_start < kMagic.size() || footer.summary_start > footer_at)
    throw FormatError(f.name(), footer_at,
                      "corrupted: footer summary_start " + std::to_string(footer.summary_start) +
                          " is outside the file's records (8 .. " + std::to_string(footer_at) + ")");
  if (footer.summary_offset_start != 0 &&
      (footer.summary_offset_start < footer.summary_start || footer.summary_offset_start > footer_at))
    throw FormatError(f.name(), footer_at,
                      "corrupted: footer summary_offset_start " + std::to_string(footer.summary_offset_start) +
                          " is outside the summary section");

  std::vector<std::byte> section;
  f.read(footer.summary_start, footer_at - footer.summary_start, section, "summary section");
  if (footer.summary_crc != 0) {
    std::uint32_t crc = crc32(section);
    crc = crc32_update(crc, std::span<const std::byte>(bytes).first(kRecordPrefixBytes + 16));
    if (crc != footer.summary_crc)
      throw FormatError(f.name(), footer.summary_start,
                        "corrupted: summary CRC " + hex32(crc) + " differs from the footer's " + hex32(footer.summary_crc));
  }
  ByteCursor c(section, footer.summary_start, f.name(), "summary section");
  std::map<std::uint64_t, std::uint8_t> opcode_at;
  while (!c.at_end()) {
    const std::uint64_t at = c.offset();
    const std::uint8_t opcode = c.u8("opcode");
    const std::uint64_t length = c.u64("length");
    opcode_at[at] = opcode;
    ByteCursor r = c.nested(c.take(length, opcode_name(opcode) + " record"), opcode_name(opcode));
    switch (static_cast<Opcode>(opcode)) {
      case Opcode::kSchema: {
        Schema s = detail::parse_schema(r);
        summary_.schemas[s.id] = std::move(s);
        break;
      }
      case Opcode::kChannel: {
        Channel ch = detail::parse_channel(r);
        if (ch.schema_id != 0 && !summary_.schemas.count(ch.schema_id))
          throw FormatError(f.name(), at,
                            "Channel '" + ch.topic + "' refers to schema " + std::to_string(ch.schema_id) +
                                ", which the summary does not hold");
        summary_.channels[ch.id] = std::move(ch);
        break;
      }
      case Opcode::kChunkIndex: summary_.chunk_indexes.push_back(detail::parse_chunk_index(r)); break;
      case Opcode::kStatistics: summary_.statistics = detail::parse_statistics(r); break;
      case Opcode::kSummaryOffset: summary_.summary_offsets.push_back(detail::parse_summary_offset(r)); break;
      case Opcode::kMetadataIndex: summary_.metadata_indexes.push_back(detail::parse_metadata_index(r)); break;
      case Opcode::kAttachmentIndex:
        summary_.attachment_indexes.push_back(detail::parse_attachment_index(r));
        break;
      default: break;
    }
  }
  for (const auto& g : summary_.summary_offsets) {
    const auto it = opcode_at.find(g.group_start);
    if (it == opcode_at.end() || it->second != g.group_opcode)
      throw FormatError(f.name(), g.group_start,
                        "SummaryOffset for " + opcode_name(g.group_opcode) + " records points to " +
                            (it == opcode_at.end() ? std::string("no record start") : opcode_name(it->second)));
  }
  // The smallest Chunk record: prefix, three times and the record length (uint64), the
  // CRC and the compression string's length (uint32).
  constexpr std::uint64_t kMinChunkRecordBytes = kRecordPrefixBytes + 8 + 8 + 8 + 4 + 4 + 8;
  for (const auto& ci : summary_.chunk_indexes) {
    // Written so that no sum can wrap: a huge chunk_length must not pass as small.
    if (ci.chunk_start_offset < kMagic.size() || ci.chunk_length > footer.summary_start ||
        ci.chunk_start_offset > footer.summary_start - ci.chunk_length)
      throw FormatError(f.name(), ci.chunk_start_offset,
                        "ChunkIndex points to a chunk of " + std::to_string(ci.chunk_length) +
                            " bytes outside the data section");
    if (ci.chunk_length < kMinChunkRecordBytes)
      throw FormatError(f.name(), ci.chunk_start_offset,
                        "ChunkIndex gives a chunk length of " + std::to_string(ci.chunk_length) +
                            " bytes, less than the " + std::to_string(kMinChunkRecordBytes) + " of an empty Chunk record");
  }
  for (const auto& mi : summary_.metadata_indexes) {
    if (mi.offset < kMagic.size() || mi.length < kRecordPrefixBytes || mi.offset + mi.length > footer.summary_start)
      throw FormatError(f.name(), mi.offset,
                        "MetadataIndex '" + mi.name + "' points to " + std::to_string(mi.length) +
                            " bytes outside the data section");
  }
  std::sort(summary_.metadata_indexes.begin(), summary_.metadata_indexes.end(),
            [](const MetadataIndex& a, const MetadataIndex& b) { return a.offset < b.offset; });
  std::sort(summary_.chunk_indexes.begin(), summary_.chunk_indexes.end(),
            [](const ChunkIndex& a, const ChunkIndex& b) { return a.chunk_start_offset < b.chunk_start_offset; });
}

void Reader::for_each_message(const MessageCallback& callback) const {
  for (const auto& ci : summary_.chunk_indexes) for_each_message_in_chunk(ci, callback);
}

void Reader::for_each_message_in_chunk(const ChunkIndex& ci, const MessageCallback& callback) const {
  const FileSource& f = *file_;
  std::vector<std::byte> bytes;
  ByteCursor c = read_indexed_record(f, ci.chunk_start_offset, ci.chunk_length, Opcode::kChunk, "ChunkIndex",
                                     "a Chunk", bytes);
  const detail::ChunkHeader h = detail::parse_chunk(c);
  if (!h.compression.empty())
    throw FormatError(f.name(), ci.chunk_start_offset, "Chunk compression '" + h.compression + "' is not supported");
  if (h.uncompressed_crc != 0 && crc32(h.records) != h.uncompressed_crc)
    throw FormatError(f.name(), ci.chunk_start_offset,
                      "corrupted: Chunk CRC " + hex32(crc32(h.records)) + " differs from the stored " +
                          hex32(h.uncompressed_crc));
  ByteCursor records = c.nested(h.records, "Chunk records");
  while (!records.at_end()) {
    const std::uint64_t at = records.offset();
    const std::uint8_t opcode = records.u8("opcode");
    const std::uint64_t length = records.u64("length");
    ByteCursor r = records.nested(records.take(length, opcode_name(opcode) + " record in chunk"), opcode_name(opcode));
    if (static_cast<Opcode>(opcode) != Opcode::kMessage) continue;
    const MessageView m = detail::parse_message(r);
    const auto channel = summary_.channels.find(m.channel_id);
    if (channel == summary_.channels.end())
      throw FormatError(f.name(), at,
                        "Message on channel " + std::to_string(m.channel_id) + ", which the summary does not hold");
    callback(channel->second, m);
  }
}

std::vector<MetadataRecord> Reader::metadata() const {
  return read_named_records(*file_, summary_.metadata_indexes, Opcode::kMetadata, "MetadataIndex",
                            "a Metadata record", &detail::parse_metadata);
}

std::vector<Attachment> Reader::attachments() const {
  return read_named_records(*file_, summary_.attachment_indexes, Opcode::kAttachment, "AttachmentIndex",
                            "an Attachment record", &detail::parse_attachment);
}

ValidationReport validate(const std::filesystem::path& path) {
  // The data section first: a truncated file is then reported at the record it cuts.
  FileSource file(path);
  const detail::ScanResult scan = detail::scan_data_section(file, detail::ScanMode::kStrict, {});
  const Reader reader(path);  // footer, summary CRC, summary offsets
  const Summary& s = reader.summary();
  const std::string& name = file.name();
  (void)reader.metadata();     // every MetadataIndex points at its Metadata record
  (void)reader.attachments();  // every AttachmentIndex at its Attachment, CRC checked
  if (!scan.data_end_offset) throw FormatError(name, scan.end_of_good_records, "no DataEnd record");
  const std::uint64_t data_end_length = kRecordPrefixBytes + 4;
  if (*scan.data_end_offset + data_end_length != s.footer.summary_start)
    throw FormatError(name, *scan.data_end_offset,
                      "the summary does not start right after DataEnd (footer summary_start " +
                          std::to_string(s.footer.summary_start) + ")");
  if (scan.stored_data_crc != 0 && scan.stored_data_crc != scan.computed_data_crc)
    throw FormatError(name, *scan.data_end_offset,
                      "corrupted: data section CRC " + hex32(scan.computed_data_crc) + " differs from DataEnd's " +
                          hex32(scan.stored_data_crc));
  if (s.statistics) {
    const Statistics& st = *s.statistics;
    auto mismatch = [&](const std::string& field, std::uint64_t stored, std::uint64_t found) {
      if (stored != found)
        throw FormatError(name, s.footer.summary_start,
                          "Statistics " + field + " is " + std::to_string(stored) + " but the data section holds " +
                              std::to_string(found));
    };
    mismatch("message_count", st.message_count, scan.message_count);
    mismatch("chunk_count", st.chunk_count, scan.chunks.size());
    mismatch("schema_count", st.schema_count, scan.schemas.size());
    mismatch("channel_count", st.channel_count, scan.channels.size());
    mismatch("metadata_count", st.metadata_count, scan.metadata_count);
    mismatch("attachment_count", st.attachment_count, scan.attachment_count);
    if (scan.message_count > 0) {
      mismatch("message_start_time", st.message_start_time_ns, scan.message_start_time_ns);
      mismatch("message_end_time", st.message_end_time_ns, scan.message_end_time_ns);
    }
    for (const auto& [channel, count] : scan.channel_message_counts) {
      const auto it = st.channel_message_counts.find(channel);
      mismatch("count of channel " + std::to_string(channel), it == st.channel_message_counts.end() ? 0 : it->second,
               count);
    }
  }
  if (s.chunk_indexes.size() != scan.chunks.size())
    throw FormatError(name, s.footer.summary_start,
                      "the summary indexes " + std::to_string(s.chunk_indexes.size()) + " chunks but the data section holds " +
                          std::to_string(scan.chunks.size()));
  for (const auto& ci : s.chunk_indexes) {
    const auto it = scan.chunks.find(ci.chunk_start_offset);
    if (it == scan.chunks.end() || it->second != ci.chunk_length)
      throw FormatError(name, ci.chunk_start_offset, "ChunkIndex does not match a Chunk record at this offset");
    for (const auto& [channel, offset] : ci.message_index_offsets) {
      const auto mi = scan.message_indexes.find(offset);
      if (mi == scan.message_indexes.end() || mi->second != channel)
        throw FormatError(name, offset,
                          "ChunkIndex names a MessageIndex of channel " + std::to_string(channel) +
                              " here, but there is none");
    }
  }
  for (const auto& [id, channel] : scan.channels) {
    if (!s.channels.count(id))
      throw FormatError(name, s.footer.summary_start, "channel " + std::to_string(id) + " ('" + channel.topic +
                                                          "') is missing from the summary");
  }
  return {scan.message_count, scan.chunks.size(), scan.schemas.size(), scan.channels.size(), file.size()};
}

}  // namespace tf::mcap
