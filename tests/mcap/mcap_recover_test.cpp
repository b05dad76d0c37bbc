// A writer that dies leaves only complete chunks behind; recover() turns any cut or
// damaged file into a valid indexed one holding every message of every intact chunk.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "mcap_fixture.hpp"
#include "tf/mcap/recover.hpp"

using namespace tf::mcap;
using namespace tf::mcap::testing;

TEST(McapRecover, ACutFileKeepsEveryCompleteChunk) {
  const auto good = temp_file("good.mcap");
  const auto sent = write_sample_file(good, 900);
  Reader reader(good);
  const Summary summary = reader.summary();
  // Messages per chunk, in order, from the intact file.
  std::vector<std::size_t> per_chunk;
  {
    std::size_t i = 0;
    for (const auto& ci : summary.chunk_indexes) {
      std::size_t n = 0;
      while (i < sent.size() && sent[i].log_time_ns <= ci.message_end_time_ns) ++n, ++i;
      per_chunk.push_back(n);
    }
  }
  const auto bytes = file_bytes(good);
  const auto cut = temp_file("cut.mcap");
  const auto out = temp_file("out.mcap");
  for (std::size_t k : {std::size_t{0}, std::size_t{1}, std::size_t{7}, summary.chunk_indexes.size() - 1}) {
    const auto& ci = summary.chunk_indexes[k];
    const std::uint64_t cut_at = ci.chunk_start_offset + ci.chunk_length / 3;  // inside chunk k
    write_bytes(cut, std::vector<char>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut_at)));
    const RecoveryReport r = recover(cut, out);
    std::size_t expected = 0;
    for (std::size_t j = 0; j < k; ++j) expected += per_chunk[j];
    EXPECT_EQ(r.chunks_kept, k);
    EXPECT_EQ(r.messages, expected);
    EXPECT_FALSE(r.input_was_finished);
    EXPECT_NE(r.stop_reason.find("offset " + std::to_string(ci.chunk_start_offset)), std::string::npos)
        << r.stop_reason;
    EXPECT_EQ(r.bytes_used, ci.chunk_start_offset);
    const ValidationReport v = validate(out);
    EXPECT_EQ(v.message_count, expected);
    const auto got = read_all(out);
    ASSERT_EQ(got.size(), expected);
    for (std::size_t i = 0; i < got.size(); ++i) expect_same(got[i], sent[i], i);
    EXPECT_EQ(Reader(out).summary().channels.at(0).metadata.at("qos"), "reliable");
  }
  for (const auto& p : {good, cut, out}) std::filesystem::remove(p);
}

TEST(McapRecover, AFileCutAtDataEndLosesNothing) {
  const auto good = temp_file("good.mcap");
  const auto sent = write_sample_file(good, 500);
  const auto summary_start = Reader(good).summary().footer.summary_start;
  auto bytes = file_bytes(good);
  bytes.resize(static_cast<std::size_t>(summary_start - 13));  // drop DataEnd, summary and footer
  const auto cut = temp_file("cut.mcap");
  const auto out = temp_file("out.mcap");
  write_bytes(cut, bytes);
  const RecoveryReport r = recover(cut, out);
  EXPECT_EQ(r.messages, sent.size());
  const auto got = read_all(out);
  ASSERT_EQ(got.size(), sent.size());
  for (std::size_t i = 0; i < got.size(); ++i) expect_same(got[i], sent[i], i);
  EXPECT_EQ(validate(out).message_count, sent.size());
  for (const auto& p : {good, cut, out}) std::filesystem::remove(p);
}

TEST(McapRecover, ACorruptChunkIsSkippedAndTheRestKept) {
  const auto good = temp_file("good.mcap");
  const auto sent = write_sample_file(good, 600);
  const Summary summary = Reader(good).summary();
  const auto& damaged = summary.chunk_indexes.at(4);
  auto bytes = file_bytes(good);
  bytes[static_cast<std::size_t>(damaged.chunk_start_offset + damaged.chunk_length - 5)] ^= 0x10;
  const auto bad = temp_file("bad.mcap");
  const auto out = temp_file("out.mcap");
  write_bytes(bad, bytes);
  const RecoveryReport r = recover(bad, out);
  EXPECT_EQ(r.chunks_corrupt, 1u);
  EXPECT_EQ(r.chunks_kept, summary.chunk_indexes.size() - 1);
  std::vector<SentMessage> expected;
  for (const auto& m : sent)
    if (m.log_time_ns < damaged.message_start_time_ns || m.log_time_ns > damaged.message_end_time_ns)
      expected.push_back(m);
  const auto got = read_all(out);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) expect_same(got[i], expected[i], i);
  validate(out);
  for (const auto& p : {good, bad, out}) std::filesystem::remove(p);
}

TEST(McapRecover, AWriterKilledMidRunLeavesItsFlushedChunks) {
  const auto crashed = temp_file("crashed.mcap");
  const auto out = temp_file("out.mcap");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The writer never reaches close(): the process dies with a chunk still open.
    std::vector<SentMessage> sent;
    {
      WriterOptions o;
      o.chunk_size_bytes = 1024;
      auto* writer = new Writer(crashed, o);  // leaked on purpose: no destructor runs
      const auto s = writer->add_schema("demo::A", "omgidl", bytes_of("module demo { struct A { double x; }; };"));
      const auto c = writer->add_channel(s, "demo/a", "cdr", {});
      std::vector<std::byte> payload(100, std::byte{0x5A});
      for (std::uint64_t i = 0; i < 1005; ++i) writer->write_message(c, 1000 + i, 1000 + i, payload);
    }
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_THROW(Reader r(crashed), FormatError);
  const RecoveryReport r = recover(crashed, out);
  // 100-byte payloads make 131-byte Message records: 8 per 1 KiB chunk, 125 full chunks.
  EXPECT_EQ(r.chunks_kept, 125u);
  EXPECT_EQ(r.messages, 1000u);
  EXPECT_EQ(validate(out).message_count, 1000u);
  std::uint64_t expected_time = 1000;
  std::uint32_t expected_sequence = 0;
  Reader(out).for_each_message([&](const Channel& ch, const MessageView& m) {
    EXPECT_EQ(ch.topic, "demo/a");
    EXPECT_EQ(m.log_time_ns, expected_time++);
    EXPECT_EQ(m.sequence, expected_sequence++);
  });
  for (const auto& p : {crashed, out}) std::filesystem::remove(p);
}

TEST(McapRecover, RefusesToOverwriteItsInputAndNonMcapFiles) {
  const auto good = temp_file("good.mcap");
  write_sample_file(good, 10);
  EXPECT_THROW(recover(good, good), std::invalid_argument);
  const auto junk = temp_file("junk.mcap");
  write_bytes(junk, std::vector<char>(50, 'j'));
  EXPECT_THROW(recover(junk, temp_file("x.mcap")), FormatError);
  for (const auto& p : {good, junk}) std::filesystem::remove(p);
}
