// LogTimeOrder (what replay publishes in): every message once, in log-time order across
// overlapping chunks, equal times in file order, the start filter, rewind.
#include <gtest/gtest.h>

#include <algorithm>

#include "mcap_fixture.hpp"
#include "tf/mcap/log_time_order.hpp"

using namespace tf::mcap;
using namespace tf::mcap::testing;

namespace {

struct Written {
  std::uint64_t log_time_ns;
  std::size_t index;  // position in the file
};

/// Messages whose log times step back now and then (a clock adjusted under the logger),
/// in chunks of ~1 KiB, so chunk time ranges overlap; pairs of equal times in one chunk.
std::vector<Written> write_overlapping(const std::filesystem::path& path) {
  WriterOptions o;
  o.chunk_size_bytes = 1024;
  Writer w(path, o);
  const auto ch = w.add_channel(0, "demo/x", "cdr", {});
  std::vector<Written> out;
  for (std::size_t i = 0; i < 400; ++i) {
    std::uint64_t t = 1'000'000 + 1000 * static_cast<std::uint64_t>(i);
    if (i % 37 == 5) t -= 30'000;   // jumps back across a few chunks
    if (i % 11 == 3) t = out.back().log_time_ns;  // equal to the previous one
    std::vector<std::byte> payload(40, static_cast<std::byte>(i));
    payload[0] = static_cast<std::byte>(i & 0xFF);
    payload[1] = static_cast<std::byte>(i >> 8);
    w.write_message(ch, t, t, payload);
    out.push_back({t, i});
  }
  w.close();
  return out;
}

std::size_t index_of(const MessageView& m) {
  return static_cast<std::size_t>(m.data[0]) | (static_cast<std::size_t>(m.data[1]) << 8);
}

}  // namespace

TEST(LogTimeOrder, MergesOverlappingChunksInLogTimeOrderKeepingFileOrderForTies) {
  const auto path = temp_file("overlap.mcap");
  auto written = write_overlapping(path);
  Reader reader(path);
  ASSERT_GT(reader.summary().chunk_indexes.size(), 10u);
  std::stable_sort(written.begin(), written.end(),
                   [](const Written& a, const Written& b) { return a.log_time_ns < b.log_time_ns; });
  LogTimeOrder order(reader);
  for (int pass = 0; pass < 2; ++pass) {
    std::size_t k = 0;
    while (const auto m = order.next()) {
      ASSERT_LT(k, written.size());
      EXPECT_EQ(m->log_time_ns, written[k].log_time_ns) << k;
      EXPECT_EQ(index_of(*m), written[k].index) << "pass " << pass << " position " << k;
      ++k;
    }
    EXPECT_EQ(k, written.size());
    order.rewind();
  }
  std::filesystem::remove(path);
}

TEST(LogTimeOrder, StartsAtTheGivenLogTime) {
  const auto path = temp_file("start.mcap");
  const auto written = write_overlapping(path);
  Reader reader(path);
  const std::uint64_t start = 1'000'000 + 250'500;
  std::size_t expected = 0;
  for (const auto& w : written) expected += w.log_time_ns >= start ? 1 : 0;
  LogTimeOrder order(reader, start);
  std::size_t k = 0;
  std::uint64_t last = 0;
  while (const auto m = order.next()) {
    EXPECT_GE(m->log_time_ns, start);
    EXPECT_GE(m->log_time_ns, last);
    last = m->log_time_ns;
    ++k;
  }
  EXPECT_EQ(k, expected);
  EXPECT_GT(expected, 0u);
  EXPECT_LT(expected, written.size());
  std::filesystem::remove(path);
}
