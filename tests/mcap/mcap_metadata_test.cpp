// Metadata records: written between chunks, indexed in the summary, read back by name
// and value; a damaged index is refused with the file and offset.
#include <gtest/gtest.h>

#include "mcap_fixture.hpp"
#include "tf/mcap/error.hpp"

namespace tf::mcap {
namespace {

using testing::bytes_of;
using testing::temp_file;

TEST(McapMetadata, RecordsComeBackInOrderAndTheFileStaysValid) {
  const auto path = temp_file("meta.mcap");
  const std::string yaml = "name: x\nduration_s: 2.5\n# a comment with \"quotes\" and\ttabs\n";
  {
    WriterOptions options;
    options.chunk_size_bytes = 1024;
    Writer w(path, options);
    const auto schema = w.add_schema("S", "omgidl", bytes_of("struct S { double x; };"));
    const auto channel = w.add_channel(schema, "t", "cdr", {});
    w.write_metadata("first", {{"scenario_yaml", yaml}, {"seed", "7"}});
    for (std::uint64_t i = 0; i < 200; ++i) w.write_message(channel, i, i, bytes_of(std::string(40, 'a')));
    w.write_metadata("second", {});
    w.close();
  }
  const ValidationReport report = validate(path);
  EXPECT_EQ(report.message_count, 200u);
  Reader reader(path);
  ASSERT_TRUE(reader.summary().statistics.has_value());
  EXPECT_EQ(reader.summary().statistics->metadata_count, 2u);
  const auto records = reader.metadata();
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].name, "first");
  EXPECT_EQ(records[0].metadata.at("scenario_yaml"), yaml);
  EXPECT_EQ(records[0].metadata.at("seed"), "7");
  EXPECT_EQ(records[1].name, "second");
  EXPECT_TRUE(records[1].metadata.empty());
  std::filesystem::remove(path);
}

TEST(McapMetadata, AFileWithoutMetadataHasNone) {
  const auto path = temp_file("nometa.mcap");
  testing::write_sample_file(path, 30);
  Reader reader(path);
  EXPECT_TRUE(reader.metadata().empty());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tf::mcap
