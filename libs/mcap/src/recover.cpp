#include "tf/mcap/recover.hpp"

#include <map>
#include <optional>
#include <stdexcept>

#include "file_source.hpp"
#include "scan.hpp"

namespace tf::mcap {

RecoveryReport recover(const std::filesystem::path& input, const std::filesystem::path& output,
                       const WriterOptions& options) {
  std::error_code ec;
  if (std::filesystem::exists(output, ec) && std::filesystem::equivalent(input, output, ec))
    throw std::invalid_argument("recover: the output " + output.string() + " is the input; name another file");
  detail::FileSource file(input);
  file.expect_magic(0, "opening");

  std::optional<Writer> writer;
  std::map<std::uint16_t, std::uint16_t> schema_ids;   // input id -> output id
  std::map<std::uint16_t, std::uint16_t> channel_ids;
  RecoveryReport report;
  report.input_size = file.size();

  // The Header comes first; the writer needs it before anything else.
  auto ensure_writer = [&](const Header& header) {
    if (writer) return;
    WriterOptions o = options;
    o.profile = header.profile;
    o.library = header.library.empty() ? options.library : header.library + " (recovered by " + options.library + ")";
    writer.emplace(output, o);
  };
  detail::ScanCallbacks callbacks;
  Header header_seen;
  bool header_known = false;
  callbacks.on_schema = [&](const Schema& s) {
    ensure_writer(header_known ? header_seen : Header{});
    schema_ids[s.id] = writer->add_schema(s.name, s.encoding, s.data);
  };
  callbacks.on_channel = [&](const Channel& c) {
    ensure_writer(header_known ? header_seen : Header{});
    const std::uint16_t schema = c.schema_id == 0 ? 0 : schema_ids.at(c.schema_id);
    channel_ids[c.id] = writer->add_channel(schema, c.topic, c.message_encoding, c.metadata);
  };
  callbacks.on_messages = [&](std::span<const MessageView> messages) {
    for (MessageView m : messages) {
      m.channel_id = channel_ids.at(m.channel_id);
      writer->write_message(m);
      ++report.messages;
    }
  };
  // Metadata (the run's scenario) and attachments are top-level records between chunks;
  // they are carried over in file order.
  callbacks.on_metadata = [&](const MetadataRecord& m) {
    ensure_writer(header_known ? header_seen : Header{});
    writer->write_metadata(m.name, m.metadata);
    ++report.metadata_records;
  };
  callbacks.on_attachment = [&](const Attachment& a) {
    ensure_writer(header_known ? header_seen : Header{});
    writer->write_attachment(a);
    ++report.attachments;
  };
  // Peek at the Header so the recovered file keeps its profile and library.
  {
    try {
      detail::FileSource peek(input);
      std::vector<std::byte> prefix;
      peek.read(kMagic.size(), kRecordPrefixBytes, prefix, "Header record prefix");
      if (static_cast<Opcode>(prefix[0]) == Opcode::kHeader) {
        std::uint64_t length = 0;
        for (int i = 0; i < 8; ++i) length |= static_cast<std::uint64_t>(prefix[1 + static_cast<std::size_t>(i)]) << (8 * i);
        std::vector<std::byte> content;
        peek.read(kMagic.size() + kRecordPrefixBytes, length, content, "Header record content");
        auto read_string = [&](std::size_t& pos) {
          if (pos + 4 > content.size()) throw std::out_of_range("header");
          std::uint32_t n = 0;
          for (int i = 0; i < 4; ++i) n |= static_cast<std::uint32_t>(content[pos + static_cast<std::size_t>(i)]) << (8 * i);
          pos += 4;
          if (pos + n > content.size()) throw std::out_of_range("header");
          std::string s(reinterpret_cast<const char*>(content.data() + pos), n);
          pos += n;
          return s;
        };
        std::size_t pos = 0;
        header_seen.profile = read_string(pos);
        header_seen.library = read_string(pos);
        header_known = true;
      }
    } catch (const std::exception&) {
      header_known = false;  // the scan below reports the problem with its offset
    }
  }
  const detail::ScanResult scan = detail::scan_data_section(file, detail::ScanMode::kLenient, callbacks);
  ensure_writer(header_known ? header_seen : Header{});
  writer->close();

  report.chunks_kept = scan.chunks.size();
  report.chunks_corrupt = scan.corrupt_chunks;
  report.schemas = schema_ids.size();
  report.channels = channel_ids.size();
  report.bytes_used = scan.end_of_good_records;
  report.input_was_finished = scan.data_end_offset.has_value();
  if (scan.stopped) report.stop_reason = scan.stopped->what();
  return report;
}

}  // namespace tf::mcap
