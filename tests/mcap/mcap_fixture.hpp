#pragma once
// A reproducible MCAP file for the tests: two schemas, three channels, seeded payloads of
// varying size, small chunks (so there are many), and helpers to cut and damage copies.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "tf/mcap/reader.hpp"
#include "tf/mcap/writer.hpp"

namespace tf::mcap::testing {

struct SentMessage {
  std::uint16_t channel_id;
  std::uint32_t sequence;
  std::uint64_t log_time_ns;
  std::uint64_t publish_time_ns;
  std::vector<std::byte> data;
};

inline std::filesystem::path temp_file(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::filesystem::temp_directory_path() /
         ("tf-mcap-" + std::to_string(::getpid()) + "-" + test->name() + "-" + name);
}

inline std::vector<std::byte> bytes_of(const std::string& s) {
  std::vector<std::byte> b(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) b[i] = static_cast<std::byte>(s[i]);
  return b;
}

/// Writes `count` messages round-robin over three channels; returns what was written.
inline std::vector<SentMessage> write_sample_file(const std::filesystem::path& path, std::size_t count,
                                                  std::uint64_t chunk_size_bytes = 1024, bool close = true) {
  std::mt19937_64 rng(20240607);
  WriterOptions options;
  options.chunk_size_bytes = chunk_size_bytes;
  std::vector<SentMessage> sent;
  Writer writer(path, options);
  const auto s1 = writer.add_schema("demo::A", "omgidl", bytes_of("module demo { struct A { double x; }; };"));
  const auto s2 = writer.add_schema("demo::B", "omgidl", bytes_of("module demo { struct B { string s; }; };"));
  const std::uint16_t channels[3] = {
      writer.add_channel(s1, "demo/a", "cdr", {{"qos", "reliable"}, {"type", "demo::A"}}),
      writer.add_channel(s2, "demo/b", "cdr", {{"type", "demo::B"}}),
      writer.add_channel(s1, "demo/a2", "cdr", {}),
  };
  std::uniform_int_distribution<int> size(0, 200);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uint32_t sequence[3] = {0, 0, 0};
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t c = i % 3;
    SentMessage m{channels[c], sequence[c]++, 1'000'000'000ull + 1000ull * i, 999'000'000ull + 1000ull * i, {}};
    m.data.resize(static_cast<std::size_t>(size(rng)));
    for (auto& b : m.data) b = static_cast<std::byte>(byte(rng));
    writer.write_message(m.channel_id, m.log_time_ns, m.publish_time_ns, m.data);
    sent.push_back(std::move(m));
  }
  if (close) writer.close();
  return sent;
}

inline std::vector<SentMessage> read_all(const std::filesystem::path& path) {
  std::vector<SentMessage> got;
  Reader reader(path);
  reader.for_each_message([&](const Channel& channel, const MessageView& m) {
    got.push_back({channel.id, m.sequence, m.log_time_ns, m.publish_time_ns, {m.data.begin(), m.data.end()}});
  });
  return got;
}

inline std::vector<char> file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::filesystem::path& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline void expect_same(const SentMessage& a, const SentMessage& b, std::size_t i) {
  EXPECT_EQ(a.channel_id, b.channel_id) << i;
  EXPECT_EQ(a.sequence, b.sequence) << i;
  EXPECT_EQ(a.log_time_ns, b.log_time_ns) << i;
  EXPECT_EQ(a.publish_time_ns, b.publish_time_ns) << i;
  EXPECT_EQ(a.data, b.data) << i;
}

}  // namespace tf::mcap::testing
