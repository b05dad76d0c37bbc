#include "tf/mcap/writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "record_codec.hpp"
#include "tf/mcap/crc32.hpp"

namespace tf::mcap {

using detail::ByteWriter;

namespace {

/// An anonymous read/write file for the summary's chunk indexes: in the output's
/// directory (O_TMPFILE: no name, gone when closed or when the process dies; else a named
/// file unlinked at once), rather than in /tmp, which may be a tmpfs (memory). Where the
/// output's directory takes no files (e.g. the output is /proc/self/fd/N), tmpfile().
std::FILE* open_spill_file(const std::filesystem::path& output) {
  std::filesystem::path dir = output.parent_path();
  if (dir.empty()) dir = ".";
  int fd = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd < 0) {
    std::string name = (dir / ("." + output.filename().string() + ".chunk-index-XXXXXX")).string();
    fd = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd >= 0) ::unlink(name.c_str());
  }
  if (fd < 0) {
    if (std::FILE* f = std::tmpfile()) return f;
    throw std::runtime_error(output.string() + ": cannot create the chunk index spill file (in " + dir.string() +
                             " or the temporary directory): " + std::strerror(errno));
  }
  std::FILE* f = ::fdopen(fd, "w+b");
  if (f == nullptr) {
    ::close(fd);
    throw std::runtime_error(output.string() + ": cannot open the chunk index spill file: " + std::strerror(errno));
  }
  return f;
}

}  // namespace

void WriterOptions::validate() const {
  if (chunk_size_bytes < 1024 || chunk_size_bytes > (1ull << 30)) {
    throw std::invalid_argument("WriterOptions.chunk_size_bytes: expected 1024 .. 1073741824 bytes, got " +
                                std::to_string(chunk_size_bytes));
  }
}

Writer::Writer(const std::filesystem::path& path, WriterOptions options) : path_(path), options_(std::move(options)) {
  options_.validate();
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(path.string() + ": cannot create: " + std::strerror(errno));
  try {
    chunk_index_spill_ = open_spill_file(path);
  } catch (...) {
    std::fclose(file_);
    file_ = nullptr;
    throw;
  }
  chunk_records_.reserve(static_cast<std::size_t>(options_.chunk_size_bytes) + 4096);
  std::vector<std::byte> head(kMagic.size());
  std::memcpy(head.data(), kMagic.data(), kMagic.size());
  ByteWriter w(head);
  detail::encode(w, Header{options_.profile, options_.library});
  write_bytes(head, true);
}

Writer::~Writer() {
  if (file_ != nullptr) {
    try {
      close();
    } catch (...) {
      std::fclose(file_);
      file_ = nullptr;
    }
  }
  if (chunk_index_spill_ != nullptr) std::fclose(chunk_index_spill_);
}

void Writer::require_open(const char* action) const {
  if (file_ == nullptr) throw std::logic_error(path_.string() + ": " + action + " after close()");
}

void Writer::write_bytes(std::span<const std::byte> bytes, bool data_section) {
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw std::runtime_error(path_.string() + ": write failed at offset " + std::to_string(offset_) + ": " +
                             std::strerror(errno));
  }
  if (data_section) data_crc_ = crc32_update(data_crc_, bytes);
  offset_ += bytes.size();
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, std::span<const std::byte> data) {
  require_open("add_schema");
  if (schemas_.size() >= std::numeric_limits<std::uint16_t>::max())
    throw std::length_error(path_.string() + ": too many schemas");
  Schema schema{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, {data.begin(), data.end()}};
  scratch_.clear();
  ByteWriter w(scratch_);
  detail::encode(w, schema);
  write_bytes(scratch_, true);
  schemas_.push_back(std::move(schema));
  statistics_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  return schemas_.back().id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                                  const Metadata& metadata) {
  require_open("add_channel");
  if (schema_id > schemas_.size())
    throw std::invalid_argument(path_.string() + ": channel '" + topic + "' names unknown schema id " +
                                std::to_string(schema_id));
  if (channels_.size() >= std::numeric_limits<std::uint16_t>::max())
    throw std::length_error(path_.string() + ": too many channels");
  Channel channel{static_cast<std::uint16_t>(channels_.size()), schema_id, topic, message_encoding, metadata};
  scratch_.clear();
  ByteWriter w(scratch_);
  detail::encode(w, channel);
  write_bytes(scratch_, true);
  channels_.push_back(std::move(channel));
  next_sequence_.push_back(0);
  chunk_message_index_.emplace_back();
  statistics_.channel_count = static_cast<std::uint32_t>(channels_.size());
  return channels_.back().id;
}

void Writer::write_message(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                           std::span<const std::byte> data) {
  if (channel_id >= channels_.size())
    throw std::invalid_argument(path_.string() + ": message on unknown channel id " + std::to_string(channel_id));
  write_message(MessageView{channel_id, next_sequence_[channel_id], log_time_ns, publish_time_ns, data});
}

void Writer::write_message(const MessageView& message) {
  require_open("write_message");
  if (message.channel_id >= channels_.size())
    throw std::invalid_argument(path_.string() + ": message on unknown channel id " +
                                std::to_string(message.channel_id));
  next_sequence_[message.channel_id] = message.sequence + 1;
  if (chunk_records_.empty()) {
    chunk_start_ns_ = message.log_time_ns;
    chunk_end_ns_ = message.log_time_ns;
  }
  chunk_start_ns_ = std::min(chunk_start_ns_, message.log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, message.log_time_ns);
  chunk_message_index_[message.channel_id].emplace_back(message.log_time_ns, chunk_records_.size());
  ByteWriter w(chunk_records_);
  detail::encode(w, message);

  if (statistics_.message_count == 0) {
    statistics_.message_start_time_ns = message.log_time_ns;
    statistics_.message_end_time_ns = message.log_time_ns;
  }
  statistics_.message_start_time_ns = std::min(statistics_.message_start_time_ns, message.log_time_ns);
  statistics_.message_end_time_ns = std::max(statistics_.message_end_time_ns, message.log_time_ns);
  ++statistics_.message_count;
  ++statistics_.channel_message_counts[message.channel_id];

  if (chunk_records_.size() >= options_.chunk_size_bytes) write_chunk();
}

void Writer::write_metadata(const std::string& name, const Metadata& metadata) {
  require_open("write_metadata");
  scratch_.clear();
  ByteWriter w(scratch_);
  detail::encode(w, MetadataRecord{name, metadata});
  metadata_indexes_.push_back(MetadataIndex{offset_, scratch_.size(), name});
  write_bytes(scratch_, true);
  statistics_.metadata_count = static_cast<std::uint32_t>(metadata_indexes_.size());
}

void Writer::write_attachment(const Attachment& attachment) {
  require_open("write_attachment");
  // Like a Metadata record it goes straight to the file: the open chunk is written later,
  // so the record lands between chunks.
  scratch_.clear();
  ByteWriter w(scratch_);
  detail::encode(w, attachment);
  attachment_indexes_.push_back(AttachmentIndex{offset_, scratch_.size(), attachment.log_time_ns,
                                                attachment.create_time_ns, attachment.data.size(), attachment.name,
                                                attachment.media_type});
  write_bytes(scratch_, true);
  statistics_.attachment_count = static_cast<std::uint32_t>(attachment_indexes_.size());
}

void Writer::write_chunk() {
  if (chunk_records_.empty()) return;
  ChunkIndex index;
  index.message_start_time_ns = chunk_start_ns_;
  index.message_end_time_ns = chunk_end_ns_;
  index.chunk_start_offset = offset_;
  index.compression = "";
  index.compressed_size = chunk_records_.size();
  index.uncompressed_size = chunk_records_.size();

  // Chunk prefix; the records follow straight from the chunk buffer (no copy).
  scratch_.clear();
  ByteWriter w(scratch_);
  w.u8(static_cast<std::uint8_t>(Opcode::kChunk));
  const std::uint64_t content = 8 + 8 + 8 + 4 + 4 + 8 + chunk_records_.size();
  w.u64(content);
  w.u64(chunk_start_ns_);
  w.u64(chunk_end_ns_);
  w.u64(chunk_records_.size());
  w.u32(crc32(chunk_records_));
  w.string("");
  w.u64(chunk_records_.size());
  write_bytes(scratch_, true);
  write_bytes(chunk_records_, true);
  index.chunk_length = kRecordPrefixBytes + content;

  const std::uint64_t indexes_start = offset_;
  scratch_.clear();
  for (std::size_t channel = 0; channel < chunk_message_index_.size(); ++channel) {
    auto& entries = chunk_message_index_[channel];
    if (entries.empty()) continue;  // a channel with no message in this chunk has no index
    std::stable_sort(entries.begin(), entries.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    const auto id = static_cast<std::uint16_t>(channel);
    index.message_index_offsets[id] = indexes_start + scratch_.size();
    ByteWriter iw(scratch_);
    detail::encode_message_index(iw, id, entries);
  }
  write_bytes(scratch_, true);
  index.message_index_length = offset_ - indexes_start;

  // The chunk index goes to the spill file, encoded as the summary will hold it.
  scratch_.clear();
  ByteWriter cw(scratch_);
  detail::encode(cw, index);
  if (std::fwrite(scratch_.data(), 1, scratch_.size(), chunk_index_spill_) != scratch_.size())
    throw std::runtime_error(path_.string() + ": writing the chunk index spill file failed: " + std::strerror(errno));
  chunk_index_bytes_ += scratch_.size();
  ++statistics_.chunk_count;

  chunk_records_.clear();
  for (auto& entries : chunk_message_index_) entries.clear();
  if (std::fflush(file_) != 0)
    throw std::runtime_error(path_.string() + ": flush failed: " + std::strerror(errno));
}

void Writer::flush() {
  require_open("flush");
  write_chunk();
  if (std::fflush(file_) != 0)
    throw std::runtime_error(path_.string() + ": flush failed: " + std::strerror(errno));
}

void Writer::close() {
  require_open("close");
  write_chunk();
  scratch_.clear();
  {
    ByteWriter w(scratch_);
    detail::encode_data_end(w, data_crc_);
  }
  write_bytes(scratch_, false);

  write_summary();
  std::fclose(chunk_index_spill_);
  chunk_index_spill_ = nullptr;

  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) throw std::runtime_error(path_.string() + ": close failed: " + std::strerror(errno));
}

void Writer::write_summary() {
  // Summary: each group's records, with a SummaryOffset for every non-empty group. The
  // chunk index group streams from the spill file; the CRC is accumulated piece by piece
  // (it covers the summary and the footer up to, not including, the CRC field).
  const std::uint64_t summary_start = offset_;
  std::uint32_t crc = 0;
  auto emit = [&](std::span<const std::byte> bytes) {
    write_bytes(bytes, false);
    crc = crc32_update(crc, bytes);
  };
  std::vector<SummaryOffset> groups;
  std::vector<std::byte> part;
  auto group = [&](Opcode opcode, auto&& encode_records) {
    part.clear();
    ByteWriter w(part);
    encode_records(w);
    if (!part.empty()) groups.push_back({static_cast<std::uint8_t>(opcode), offset_, part.size()});
    emit(part);
  };
  group(Opcode::kSchema, [&](ByteWriter& w) {
    for (const auto& s : schemas_) detail::encode(w, s);
  });
  group(Opcode::kChannel, [&](ByteWriter& w) {
    for (const auto& c : channels_) detail::encode(w, c);
  });
  group(Opcode::kStatistics, [&](ByteWriter& w) { detail::encode(w, statistics_); });
  if (chunk_index_bytes_ > 0) {
    groups.push_back({static_cast<std::uint8_t>(Opcode::kChunkIndex), offset_, chunk_index_bytes_});
    if (std::fflush(chunk_index_spill_) != 0 || std::fseek(chunk_index_spill_, 0, SEEK_SET) != 0)
      throw std::runtime_error(path_.string() + ": rewinding the chunk index spill file failed: " + std::strerror(errno));
    std::vector<std::byte> block(64 * 1024);
    std::uint64_t left = chunk_index_bytes_;
    while (left > 0) {
      const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(left, block.size()));
      if (std::fread(block.data(), 1, want, chunk_index_spill_) != want)
        throw std::runtime_error(path_.string() + ": reading the chunk index spill file back failed at byte " +
                                 std::to_string(chunk_index_bytes_ - left));
      emit(std::span<const std::byte>(block).first(want));
      left -= want;
    }
  }
  group(Opcode::kAttachmentIndex, [&](ByteWriter& w) {
    for (const auto& a : attachment_indexes_) detail::encode(w, a);
  });
  group(Opcode::kMetadataIndex, [&](ByteWriter& w) {
    for (const auto& m : metadata_indexes_) detail::encode(w, m);
  });
  const std::uint64_t summary_offset_start = offset_;
  part.clear();
  ByteWriter w(part);
  for (const auto& g : groups) detail::encode(w, g);
  detail::encode(w, Footer{summary_start, summary_offset_start, 0});
  part.resize(part.size() - 4);  // the CRC field, written below
  crc = crc32_update(crc, part);
  w.u32(crc);
  for (unsigned char b : kMagic) part.push_back(static_cast<std::byte>(b));
  write_bytes(part, false);
}

}  // namespace tf::mcap
