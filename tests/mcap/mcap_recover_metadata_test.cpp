// recover() carries the top-level records a writer put between its chunks (the run's
// `trustfly_run` Metadata, Attachments) into the recovered file, in order, indexed; the
// ones after the cut are gone with the chunks there.
#include <gtest/gtest.h>

#include "mcap_fixture.hpp"
#include "tf/mcap/recover.hpp"

using namespace tf::mcap;
using namespace tf::mcap::testing;

namespace {

Attachment seeded_attachment(const std::string& name, std::size_t size, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Attachment a;
  a.log_time_ns = 5'000 + seed;
  a.create_time_ns = 4'000 + seed;
  a.name = name;
  a.media_type = "application/octet-stream";
  a.data.resize(size);
  for (auto& b : a.data) b = static_cast<std::byte>(rng() & 0xFFu);
  return a;
}

struct Written {
  std::vector<SentMessage> messages;
  std::uint64_t late_metadata_offset = 0;  ///< where the second Metadata record starts
};

/// Metadata "trustfly_run" first, 300 messages, an attachment, 300 more, a second
/// metadata record and an attachment, 300 more; 1 KiB chunks.
Written write_file(const std::filesystem::path& path, const Metadata& run) {
  Written w;
  WriterOptions o;
  o.chunk_size_bytes = 1024;
  Writer writer(path, o);
  const auto s = writer.add_schema("demo::A", "omgidl", bytes_of("module demo { struct A { double x; }; };"));
  const auto c = writer.add_channel(s, "demo/a", "cdr", {});
  writer.write_metadata("trustfly_run", run);
  std::uint32_t sequence = 0;
  auto messages = [&](std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      SentMessage m{c, sequence, 1000ull + sequence, 900ull + sequence, std::vector<std::byte>(60, std::byte{0x33})};
      ++sequence;
      writer.write_message(m.channel_id, m.log_time_ns, m.publish_time_ns, m.data);
      w.messages.push_back(std::move(m));
    }
  };
  messages(300);
  writer.write_attachment(seeded_attachment("first.bin", 3000, 1));
  messages(300);
  writer.flush();  // the next records follow a closed chunk: their offset is known
  w.late_metadata_offset = writer.bytes_written();
  writer.write_metadata("late", {{"k", "v"}});
  writer.write_attachment(seeded_attachment("second.bin", 10, 2));
  messages(300);
  writer.close();
  return w;
}

}  // namespace

TEST(McapRecoverMetadata, AFinishedFileKeepsEveryMetadataRecordAndAttachment) {
  const auto good = temp_file("good.mcap");
  const auto out = temp_file("out.mcap");
  const Metadata run{{"scenario_name", "hover"}, {"seed", "7"}, {"scenario_yaml", "name: hover\nduration_s: 2\n"}};
  const Written w = write_file(good, run);
  validate(good);
  // Drop the summary: what a writer killed right after its last chunk leaves.
  auto bytes = file_bytes(good);
  bytes.resize(static_cast<std::size_t>(Reader(good).summary().footer.summary_start - 13));
  const auto cut = temp_file("cut.mcap");
  write_bytes(cut, bytes);

  const RecoveryReport r = recover(cut, out);
  EXPECT_EQ(r.metadata_records, 2u);
  EXPECT_EQ(r.attachments, 2u);
  EXPECT_EQ(r.messages, w.messages.size());
  const ValidationReport v = validate(out);  // counts metadata and attachments too
  EXPECT_EQ(v.message_count, w.messages.size());
  Reader reader(out);
  const auto metadata = reader.metadata();
  ASSERT_EQ(metadata.size(), 2u);
  EXPECT_EQ(metadata[0].name, "trustfly_run");
  EXPECT_EQ(metadata[0].metadata, run);
  EXPECT_EQ(metadata[1].name, "late");
  const auto attachments = reader.attachments();
  ASSERT_EQ(attachments.size(), 2u);
  const Attachment first = seeded_attachment("first.bin", 3000, 1);
  EXPECT_EQ(attachments[0].name, first.name);
  EXPECT_EQ(attachments[0].media_type, first.media_type);
  EXPECT_EQ(attachments[0].log_time_ns, first.log_time_ns);
  EXPECT_EQ(attachments[0].create_time_ns, first.create_time_ns);
  EXPECT_EQ(attachments[0].data, first.data);
  EXPECT_EQ(attachments[1].data, seeded_attachment("second.bin", 10, 2).data);
  EXPECT_EQ(reader.summary().statistics->metadata_count, 2u);
  EXPECT_EQ(reader.summary().statistics->attachment_count, 2u);
  const auto got = read_all(out);
  ASSERT_EQ(got.size(), w.messages.size());
  for (std::size_t i = 0; i < got.size(); ++i) expect_same(got[i], w.messages[i], i);
  for (const auto& p : {good, cut, out}) std::filesystem::remove(p);
}

TEST(McapRecoverMetadata, ACutBeforeTheLateRecordsKeepsTheEarlyOnes) {
  const auto good = temp_file("good.mcap");
  const auto cut = temp_file("cut.mcap");
  const auto out = temp_file("out.mcap");
  const Written w = write_file(good, {{"scenario_name", "hover"}});
  auto bytes = file_bytes(good);
  bytes.resize(static_cast<std::size_t>(w.late_metadata_offset + 5));  // inside the late Metadata record
  write_bytes(cut, bytes);
  const RecoveryReport r = recover(cut, out);
  EXPECT_EQ(r.metadata_records, 1u);
  EXPECT_EQ(r.attachments, 1u);
  EXPECT_EQ(r.messages, 600u);  // the two flushed groups of 300; the chunk after is gone
  validate(out);
  Reader reader(out);
  ASSERT_EQ(reader.metadata().size(), 1u);
  EXPECT_EQ(reader.metadata()[0].metadata.at("scenario_name"), "hover");
  ASSERT_EQ(reader.attachments().size(), 1u);
  EXPECT_EQ(reader.attachments()[0].name, "first.bin");
  for (const auto& p : {good, cut, out}) std::filesystem::remove(p);
}

TEST(McapRecoverMetadata, ADamagedAttachmentIsReportedWithItsOffset) {
  const auto good = temp_file("good.mcap");
  const auto bad = temp_file("bad.mcap");
  write_file(good, {});
  const auto index = Reader(good).summary().attachment_indexes.at(0);
  auto bytes = file_bytes(good);
  bytes[static_cast<std::size_t>(index.offset + index.length / 2)] ^= 0x01;  // inside its data
  write_bytes(bad, bytes);
  try {
    validate(bad);
    FAIL() << "a flipped attachment byte went unnoticed";
  } catch (const FormatError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Attachment 'first.bin' CRC"), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(index.offset + kRecordPrefixBytes)), std::string::npos) << what;
  }
  for (const auto& p : {good, bad}) std::filesystem::remove(p);
}
