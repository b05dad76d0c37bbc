#pragma once
// Crash recovery: rebuilds a valid, indexed file from whatever a writer left behind. The
// data section is read record by record from the start; every complete chunk whose CRC
// holds is kept (with its messages' channels, sequence numbers and times), a chunk whose
// CRC fails is skipped, and the first truncated or unreadable record ends the scan.
#include <cstdint>
#include <filesystem>
#include <string>

#include "tf/mcap/writer.hpp"

namespace tf::mcap {

struct RecoveryReport {
  std::uint64_t messages = 0;
  std::uint64_t chunks_kept = 0;       ///< complete chunks (and top-level messages count as none)
  std::uint64_t chunks_corrupt = 0;    ///< skipped: CRC mismatch
  std::size_t schemas = 0;
  std::size_t channels = 0;
  std::uint64_t metadata_records = 0;  ///< carried over
  std::uint64_t attachments = 0;       ///< carried over
  std::uint64_t input_size = 0;
  std::uint64_t bytes_used = 0;        ///< input bytes up to the end of the last intact record
  bool input_was_finished = false;     ///< the input reached DataEnd (it had a summary)
  std::string stop_reason;             ///< why the scan ended early (offset included), or empty
};

/// Writes the recovered content of `input` to `output` (which must differ from it).
/// Throws FormatError if `input` is not an MCAP file at all (empty, foreign magic).
RecoveryReport recover(const std::filesystem::path& input, const std::filesystem::path& output,
                       const WriterOptions& options = {});

}  // namespace tf::mcap
