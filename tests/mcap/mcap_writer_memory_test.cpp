// The writer's memory does not grow with the number of chunks: the chunk indexes of the
// summary are spilled to disk (writer.hpp). glibc's heap accounting (mallinfo2) sees
// every allocation, so a writer that kept a ChunkIndex per chunk in memory (~550 B with
// its map nodes) would show ~100 kB more heap after 200 more chunks.
#include <gtest/gtest.h>
#include <malloc.h>

#include "mcap_fixture.hpp"

using namespace tf::mcap;
using namespace tf::mcap::testing;

namespace {

std::uint64_t heap_in_use() {
  const struct mallinfo2 m = ::mallinfo2();
  return m.uordblks + m.hblkhd;
}

}  // namespace

TEST(McapWriterMemory, HeapInUseDoesNotGrowWithChunks) {
  const auto path = temp_file("many-chunks.mcap");
  const std::vector<std::byte> payload(150, std::byte{0x11});
  std::uint64_t after_warmup = 0, after_more = 0, chunk_index_bytes = 0;
  {
    Writer writer(path);
    const auto s = writer.add_schema("demo::A", "omgidl", payload);
    std::vector<std::uint16_t> channels;
    for (int c = 0; c < 5; ++c) channels.push_back(writer.add_channel(s, "demo/" + std::to_string(c), "cdr", {}));
    std::uint64_t t = 0;
    auto chunks = [&](int n) {
      for (int k = 0; k < n; ++k) {
        for (std::size_t m = 0; m < 40; ++m) {
          ++t;
          writer.write_message(channels[m % channels.size()], t, t, payload);
        }
        writer.flush();  // one chunk, as the logger's flush interval closes one
      }
    };
    chunks(100);  // buffers reach their steady size
    after_warmup = heap_in_use();
    chunks(200);
    after_more = heap_in_use();
    chunk_index_bytes = writer.chunk_index_bytes();
    writer.close();
  }
  // 200 chunks with 5 channels: the spilled records are 73 + 10 x 5 bytes each.
  EXPECT_EQ(chunk_index_bytes, 300u * (73u + 50u));
  EXPECT_LE(after_more, after_warmup + 1024) << "heap grew by " << (after_more - after_warmup) << " B over 200 chunks";
  const ValidationReport v = validate(path);
  EXPECT_EQ(v.chunk_count, 300u);
  EXPECT_EQ(v.message_count, 300u * 40u);
  std::filesystem::remove(path);
}
