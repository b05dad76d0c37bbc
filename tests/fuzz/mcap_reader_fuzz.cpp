// libFuzzer target for libs/mcap's readers on arbitrary bytes: the indexed Reader (summary,
// every message, the log-time merge replay uses), the full validate() pass, and crash
// recovery. Expected outcome for bad input: FormatError. Anything else (another
// exception, a sanitizer report, a recovered file that does not validate) is a bug.
// Built by tests/fuzz/run-fuzz.sh with clang -fsanitize=fuzzer,address,undefined.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "memory_file.hpp"
#include "tf/mcap/log_time_order.hpp"
#include "tf/mcap/reader.hpp"
#include "tf/mcap/recover.hpp"

namespace {

using tf::fuzz::MemoryFile;

[[noreturn]] void bug(const char* what, std::uint64_t a, std::uint64_t b) {
  std::fprintf(stderr, "invariant broken: %s (%llu vs %llu)\n", what, static_cast<unsigned long long>(a),
               static_cast<unsigned long long>(b));
  std::abort();
}

}  // namespace

/// The indexed reader on a copy whose footer summary_crc is zeroed ("not computed"): the
/// summary CRC would otherwise reject nearly every mutation of the summary before its
/// records are parsed.
void read_without_summary_crc(MemoryFile& file, const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kCrcFromEnd = 8 + 4;  // closing magic, then the CRC before it
  if (size < 8 + 29 + 8) return;
  std::vector<std::uint8_t> copy(data, data + size);
  for (std::size_t i = 0; i < 4; ++i) copy[size - kCrcFromEnd + i] = 0;
  file.assign(copy.data(), copy.size());
  try {
    const tf::mcap::Reader reader(file.path());
    std::uint64_t n = 0;
    reader.for_each_message([&](const tf::mcap::Channel&, const tf::mcap::MessageView&) { ++n; });
    tf::mcap::LogTimeOrder order(reader);
    std::uint64_t merged = 0;
    while (order.next()) ++merged;
    if (merged != n) bug("log-time merge count differs from the indexed read (summary CRC zeroed)", merged, n);
  } catch (const tf::mcap::FormatError&) {
  }
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static MemoryFile input("mcap-fuzz-input");
  static MemoryFile output("mcap-fuzz-recovered");
  read_without_summary_crc(input, data, size);
  input.assign(data, size);

  std::uint64_t indexed_messages = 0;
  bool indexed_ok = false;
  try {
    const tf::mcap::Reader reader(input.path());
    std::uint64_t bytes = 0;
    reader.for_each_message([&](const tf::mcap::Channel&, const tf::mcap::MessageView& m) {
      bytes += m.data.size();
      ++indexed_messages;
    });
    tf::mcap::LogTimeOrder order(reader);
    std::uint64_t merged = 0, last_time = 0;
    while (const auto m = order.next()) {
      if (m->log_time_ns < last_time) bug("log-time order goes backwards", m->log_time_ns, last_time);
      last_time = m->log_time_ns;
      ++merged;
    }
    if (merged != indexed_messages) bug("log-time merge count differs from the indexed read", merged, indexed_messages);
    indexed_ok = true;
  } catch (const tf::mcap::FormatError&) {
  }

  try {
    const tf::mcap::ValidationReport v = tf::mcap::validate(input.path());
    // A file that validates must read through the index, with the same messages.
    if (!indexed_ok) bug("validate() accepts a file the indexed reader refuses", 1, 0);
    if (v.message_count != indexed_messages) bug("validate() and the indexed reader count differently", v.message_count, indexed_messages);
  } catch (const tf::mcap::FormatError&) {
  }

  tf::mcap::RecoveryReport report;
  try {
    report = tf::mcap::recover(input.path(), output.path());
  } catch (const tf::mcap::FormatError&) {
    return 0;  // not an MCAP file at all
  }
  // Whatever recover() writes must be a valid file holding what it says it kept.
  const tf::mcap::ValidationReport recovered = tf::mcap::validate(output.path());
  if (recovered.message_count != report.messages) bug("recovered message count", recovered.message_count, report.messages);
  return 0;
}
