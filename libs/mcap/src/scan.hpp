#pragma once
// Record-by-record pass over the data section, shared by validate() (strict: the first
// problem throws) and recover() (lenient: stops at the first broken record, skips chunks
// whose CRC fails). Internal.
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "file_source.hpp"
#include "tf/mcap/error.hpp"
#include "tf/mcap/records.hpp"

namespace tf::mcap::detail {

enum class ScanMode { kStrict, kLenient };

struct ScanCallbacks {
  std::function<void(const Schema&)> on_schema;
  std::function<void(const Channel&)> on_channel;
  /// The messages of one complete, CRC-checked chunk (or one top-level message).
  std::function<void(std::span<const MessageView>)> on_messages;
  /// Top-level Metadata and Attachment records, in file order (an Attachment whose CRC
  /// fails is a FormatError: strict mode throws, lenient mode stops there).
  std::function<void(const MetadataRecord&)> on_metadata;
  std::function<void(const Attachment&)> on_attachment;
};

struct ScanResult {
  Header header;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::uint64_t message_count = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
  std::uint64_t message_start_time_ns = 0;
  std::uint64_t message_end_time_ns = 0;
  std::map<std::uint64_t, std::uint64_t> chunks;  ///< good chunk offset -> record length
  std::uint64_t corrupt_chunks = 0;
  std::map<std::uint64_t, std::uint16_t> message_indexes;  ///< MessageIndex offset -> channel
  std::uint64_t metadata_count = 0;
  std::uint64_t attachment_count = 0;
  std::optional<std::uint64_t> data_end_offset;  ///< where DataEnd starts, if reached
  std::uint32_t stored_data_crc = 0;
  std::uint32_t computed_data_crc = 0;  ///< over [0, data_end_offset)
  std::uint64_t end_of_good_records = 0;  ///< offset after the last intact record
  std::optional<FormatError> stopped;   ///< lenient: why the scan ended before DataEnd
};

ScanResult scan_data_section(const FileSource& file, ScanMode mode, const ScanCallbacks& callbacks);

}  // namespace tf::mcap::detail
