// Writing then reading gives back every message, schema and channel exactly; the file
// passes the full validation, and the layout is the chunked, indexed one readers need.
#include <gtest/gtest.h>

#include "mcap_fixture.hpp"
#include "tf/mcap/crc32.hpp"

using namespace tf::mcap;
using namespace tf::mcap::testing;

TEST(McapCrc32, MatchesTheStandardCheckValue) {
  // The CRC-32/ISO-HDLC check value of "123456789" (as zlib's crc32).
  const auto b = bytes_of("123456789");
  EXPECT_EQ(crc32(b), 0xCBF43926u);
  // Incremental = one shot, across the 4-byte stride boundary.
  EXPECT_EQ(crc32_update(crc32(std::span(b).first(3)), std::span(b).subspan(3)), 0xCBF43926u);
  EXPECT_EQ(crc32({}), 0u);
}

TEST(McapRoundTrip, EveryMessageComesBackExactlyThroughTheIndex) {
  const auto path = temp_file("a.mcap");
  const auto sent = write_sample_file(path, 1000);
  const auto got = read_all(path);
  ASSERT_EQ(got.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) expect_same(got[i], sent[i], i);

  Reader reader(path);
  const Summary& s = reader.summary();
  EXPECT_EQ(s.header.library, "trustfly-mcap");
  ASSERT_EQ(s.schemas.size(), 2u);
  EXPECT_EQ(s.schemas.at(1).name, "demo::A");
  EXPECT_EQ(s.schemas.at(1).encoding, "omgidl");
  ASSERT_EQ(s.channels.size(), 3u);
  EXPECT_EQ(s.channels.at(0).topic, "demo/a");
  EXPECT_EQ(s.channels.at(0).metadata.at("qos"), "reliable");
  EXPECT_EQ(s.channels.at(1).schema_id, 2);
  ASSERT_TRUE(s.statistics.has_value());
  EXPECT_EQ(s.statistics->message_count, 1000u);
  EXPECT_EQ(s.statistics->channel_message_counts.at(1), 333u);
  EXPECT_EQ(s.statistics->message_start_time_ns, 1'000'000'000u);
  EXPECT_EQ(s.statistics->message_end_time_ns, 1'000'000'000u + 999'000u);
  EXPECT_GT(s.chunk_indexes.size(), 50u);  // ~100 B per message, 1 KiB chunks
  EXPECT_EQ(s.statistics->chunk_count, s.chunk_indexes.size());
  // Schema, Channel, Statistics and ChunkIndex groups, each with a SummaryOffset.
  EXPECT_EQ(s.summary_offsets.size(), 4u);
  for (const auto& ci : s.chunk_indexes) {
    EXPECT_EQ(ci.compression, "");
    EXPECT_EQ(ci.compressed_size, ci.uncompressed_size);
    EXPECT_FALSE(ci.message_index_offsets.empty());
    EXPECT_GT(ci.message_index_length, 0u);
  }

  const ValidationReport v = validate(path);
  EXPECT_EQ(v.message_count, 1000u);
  EXPECT_EQ(v.chunk_count, s.chunk_indexes.size());
  std::filesystem::remove(path);
}

TEST(McapRoundTrip, AFileWithChannelsButNoMessagesIsValid) {
  const auto path = temp_file("empty.mcap");
  write_sample_file(path, 0);
  EXPECT_TRUE(read_all(path).empty());
  const ValidationReport v = validate(path);
  EXPECT_EQ(v.message_count, 0u);
  EXPECT_EQ(v.chunk_count, 0u);
  EXPECT_EQ(v.channel_count, 3u);
  std::filesystem::remove(path);
}

TEST(McapRoundTrip, ChunksStayNearTheConfiguredSize) {
  const auto path = temp_file("big.mcap");
  write_sample_file(path, 3000, 4096);
  Reader reader(path);
  for (std::size_t i = 0; i + 1 < reader.summary().chunk_indexes.size(); ++i) {
    const auto& ci = reader.summary().chunk_indexes[i];
    EXPECT_GE(ci.uncompressed_size, 4096u);
    EXPECT_LT(ci.uncompressed_size, 4096u + 300u);  // at most one message past the threshold
  }
  std::filesystem::remove(path);
}

TEST(McapWriterOptions, ValidateNamesTheField) {
  WriterOptions o;
  o.chunk_size_bytes = 10;
  try {
    o.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("chunk_size_bytes"), std::string::npos);
  }
}

TEST(McapWriter, RejectsUnknownIds) {
  const auto path = temp_file("ids.mcap");
  Writer writer(path);
  EXPECT_THROW(writer.add_channel(3, "x", "cdr", {}), std::invalid_argument);
  EXPECT_THROW(writer.write_message(0, 1, 1, {}), std::invalid_argument);
  writer.close();
  EXPECT_THROW(writer.close(), std::logic_error);
  std::filesystem::remove(path);
}
