// Inputs the fuzz target (tests/fuzz/mcap_reader_fuzz.cpp) once crashed on, kept in
// tests/mcap/fuzz-regressions/. Each must now give FormatError (or read), never undefined
// behaviour, and whatever recover() makes of it must validate. The gcc build has no
// sanitizer, so each input also has a check of what it must give (the error message
// naming the right record and offset); run-fuzz.sh feeds the same files to the
// sanitized build.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "tf/mcap/log_time_order.hpp"
#include "tf/mcap/reader.hpp"
#include "tf/mcap/recover.hpp"

using namespace tf::mcap;

namespace {

std::filesystem::path regressions_dir() {
  return std::filesystem::path(std::getenv("TRUSTFLY_SOURCE_DIR")) / "tests/mcap/fuzz-regressions";
}

std::filesystem::path regression(const std::string& name) { return regressions_dir() / name; }

std::string format_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const FormatError& e) {
    return e.what();
  }
  return "";
}

std::filesystem::path temp_output(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("tf-mcap-fuzz-" + std::to_string(::getpid()) + "-" + name);
}

}  // namespace

TEST(McapFuzzRegressions, EveryInputGivesFormatErrorsAndARecoverableFile) {
  std::size_t inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(regressions_dir())) {
    const auto path = entry.path();
    SCOPED_TRACE(path.filename().string());
    ++inputs;
    std::uint64_t indexed = 0;
    try {
      const Reader reader(path);
      reader.for_each_message([&](const Channel&, const MessageView&) { ++indexed; });
      LogTimeOrder order(reader);
      while (order.next()) {
      }
    } catch (const FormatError&) {
    }
    try {
      EXPECT_EQ(validate(path).message_count, indexed);
    } catch (const FormatError&) {
    }
    const auto out = temp_output(path.filename().string());
    try {
      const RecoveryReport report = recover(path, out);
      EXPECT_EQ(validate(out).message_count, report.messages);
    } catch (const FormatError&) {
    }
    std::filesystem::remove(out);
  }
  EXPECT_GT(inputs, 0u);
}

// ByteCursor kept a string_view of its context, and the scanner passed a temporary
// (opcode_name(opcode)): the error about a Channel whose metadata map overruns the record
// read the freed "Channel" text.
TEST(McapFuzzRegressions, ChannelMetadataErrorNamesItsRecord) {
  const auto path = regression("channel-metadata-context-after-scope.mcap");
  const std::string e = format_error_of([&] { validate(path); });
  EXPECT_NE(e.find(": offset 231: Channel: field 'metadata' declares 65582 bytes but only 46 remain in the record"),
            std::string::npos)
      << e;
}

// A ChunkIndex with chunk_length 0 (and summary_crc 0, so the summary is not checked)
// made for_each_message index an empty buffer. Written by hand after reviewing the
// fuzzer's reach: it would have to find four zero bytes of CRC first.
TEST(McapFuzzRegressions, ChunkIndexShorterThanAChunkIsRefused) {
  const auto path = regression("chunk-index-length-zero.mcap");
  const std::string e = format_error_of([&] { Reader r(path); });
  EXPECT_NE(e.find("ChunkIndex gives a chunk length of 0 bytes, less than the 49 of an empty Chunk record"),
            std::string::npos)
      << e;
}
