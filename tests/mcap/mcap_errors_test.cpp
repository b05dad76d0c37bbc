// Empty, truncated and corrupted files give FormatError naming the offset of the problem.
#include <gtest/gtest.h>

#include "mcap_fixture.hpp"

using namespace tf::mcap;
using namespace tf::mcap::testing;

namespace {

template <class F>
FormatError expect_format_error(F&& f) {
  try {
    f();
  } catch (const FormatError& e) {
    return e;
  }
  ADD_FAILURE() << "no FormatError";
  return FormatError("", 0, "");
}

bool contains(const FormatError& e, const std::string& text) {
  return std::string(e.what()).find(text) != std::string::npos;
}

}  // namespace

TEST(McapErrors, EmptyFileSaysEmptyAtOffsetZero) {
  const auto path = temp_file("empty.mcap");
  write_bytes(path, {});
  const auto e = expect_format_error([&] { Reader r(path); });
  EXPECT_EQ(e.offset(), 0u);
  EXPECT_TRUE(contains(e, "empty")) << e.what();
  EXPECT_TRUE(contains(e, path.string())) << e.what();
  EXPECT_TRUE(contains(expect_format_error([&] { validate(path); }), "empty"));
  std::filesystem::remove(path);
}

TEST(McapErrors, ForeignFileSaysTheMagicIsWrong) {
  const auto path = temp_file("foreign.mcap");
  write_bytes(path, std::vector<char>(100, 'x'));
  const auto e = expect_format_error([&] { validate(path); });
  EXPECT_EQ(e.offset(), 0u);
  EXPECT_TRUE(contains(e, "magic")) << e.what();
  std::filesystem::remove(path);
}

TEST(McapErrors, TruncationInsideAChunkNamesTheChunkOffset) {
  const auto good = temp_file("good.mcap");
  write_sample_file(good, 600);
  Reader reader(good);
  const auto chunk = reader.summary().chunk_indexes.at(3);
  auto bytes = file_bytes(good);
  const auto cut = temp_file("cut.mcap");
  bytes.resize(static_cast<std::size_t>(chunk.chunk_start_offset + chunk.chunk_length / 2));
  write_bytes(cut, bytes);

  // The indexed reader finds no closing magic where the file now ends.
  const auto opened = expect_format_error([&] { Reader r(cut); });
  EXPECT_EQ(opened.offset(), bytes.size() - 8);
  EXPECT_TRUE(contains(opened, "closing magic")) << opened.what();
  // The full check names the chunk that was cut and how much is missing.
  const auto checked = expect_format_error([&] { validate(cut); });
  EXPECT_EQ(checked.offset(), chunk.chunk_start_offset) << checked.what();
  EXPECT_TRUE(contains(checked, "truncated: Chunk record declares")) << checked.what();
  std::filesystem::remove(good);
  std::filesystem::remove(cut);
}

TEST(McapErrors, EveryTruncationIsAnErrorNeverACrash) {
  const auto good = temp_file("good.mcap");
  write_sample_file(good, 60);
  const auto bytes = file_bytes(good);
  const auto cut = temp_file("cut.mcap");
  for (std::size_t size = 0; size < bytes.size(); size += 11) {
    write_bytes(cut, std::vector<char>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(size)));
    const auto e = expect_format_error([&] { validate(cut); });
    EXPECT_LE(e.offset(), size) << "cut at " << size << ": " << e.what();
  }
  std::filesystem::remove(good);
  std::filesystem::remove(cut);
}

TEST(McapErrors, AFlippedByteInAChunkFailsItsCrcAtTheChunkOffset) {
  const auto good = temp_file("good.mcap");
  write_sample_file(good, 600);
  Reader reader(good);
  const auto chunk = reader.summary().chunk_indexes.at(5);
  auto bytes = file_bytes(good);
  bytes[static_cast<std::size_t>(chunk.chunk_start_offset + chunk.chunk_length - 3)] ^= 0x40;
  const auto bad = temp_file("bad.mcap");
  write_bytes(bad, bytes);

  const auto checked = expect_format_error([&] { validate(bad); });
  EXPECT_EQ(checked.offset(), chunk.chunk_start_offset);
  EXPECT_TRUE(contains(checked, "corrupted: Chunk CRC")) << checked.what();
  const auto read = expect_format_error([&] { read_all(bad); });
  EXPECT_EQ(read.offset(), chunk.chunk_start_offset);
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

TEST(McapErrors, AFlippedByteInTheSummaryFailsTheSummaryCrc) {
  const auto good = temp_file("good.mcap");
  write_sample_file(good, 100);
  Reader reader(good);
  const auto summary_start = reader.summary().footer.summary_start;
  auto bytes = file_bytes(good);
  bytes[static_cast<std::size_t>(summary_start + 20)] ^= 0x01;
  const auto bad = temp_file("bad.mcap");
  write_bytes(bad, bytes);
  const auto e = expect_format_error([&] { Reader r(bad); });
  EXPECT_EQ(e.offset(), summary_start);
  EXPECT_TRUE(contains(e, "summary CRC")) << e.what();
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

TEST(McapErrors, AFlippedByteOutsideChunksFailsTheDataSectionCrc) {
  const auto good = temp_file("good.mcap");
  write_sample_file(good, 100);
  auto bytes = file_bytes(good);
  // Offset 8 + 9 + 4 + 0 + 4: the first byte of the Header's library string.
  bytes[8 + 9 + 4 + 4] ^= 0x20;
  const auto bad = temp_file("bad.mcap");
  write_bytes(bad, bytes);
  const auto e = expect_format_error([&] { validate(bad); });
  EXPECT_TRUE(contains(e, "data section CRC")) << e.what();
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

TEST(McapErrors, AFileWithoutSummaryIsNotIndexed) {
  const auto path = temp_file("unindexed.mcap");
  // magic, Header("", ""), DataEnd(0), Footer(0, 0, 0), magic: valid but not indexed.
  std::vector<char> b = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
  auto record = [&](char opcode, std::vector<char> content) {
    b.push_back(opcode);
    const std::uint64_t n = content.size();
    for (int i = 0; i < 8; ++i) b.push_back(static_cast<char>((n >> (8 * i)) & 0xFF));
    b.insert(b.end(), content.begin(), content.end());
  };
  record(0x01, std::vector<char>(8, 0));
  record(0x0F, std::vector<char>(4, 0));
  record(0x02, std::vector<char>(20, 0));
  b.insert(b.end(), {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'});
  write_bytes(path, b);
  const auto e = expect_format_error([&] { Reader r(path); });
  EXPECT_TRUE(contains(e, "not indexed")) << e.what();
  EXPECT_EQ(e.offset(), b.size() - 8 - 29);
  std::filesystem::remove(path);
}
