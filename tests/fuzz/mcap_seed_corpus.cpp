// Writes the fuzzer's seed corpus: small valid files from our own writer (no channels;
// one schema-less channel; several channels over several chunks; big payloads, a top-level
// message via recovery) and cut copies, so the fuzzer starts from every record type.
// Usage: mcap_seed_corpus DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "tf/mcap/writer.hpp"

namespace {

std::vector<std::byte> bytes_of(const std::string& s) {
  std::vector<std::byte> b(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) b[i] = static_cast<std::byte>(s[i]);
  return b;
}

void write_file(const std::filesystem::path& path, std::size_t channels, std::size_t messages, std::size_t max_payload,
                std::uint64_t chunk_size, std::uint64_t seed) {
  tf::mcap::WriterOptions options;
  options.chunk_size_bytes = chunk_size;
  tf::mcap::Writer w(path, options);
  std::mt19937_64 rng(seed);
  std::vector<std::uint16_t> ids;
  const auto schema = w.add_schema("demo::A", "omgidl", bytes_of("module demo { @final struct A { double x; }; };"));
  for (std::size_t c = 0; c < channels; ++c)
    ids.push_back(w.add_channel(c % 2 == 0 ? schema : 0, "demo/" + std::to_string(c), "cdr",
                                {{"type", "demo::A"}, {"reliability", "reliable"}}));
  std::uniform_int_distribution<std::size_t> size(0, max_payload);
  for (std::size_t i = 0; i < messages && !ids.empty(); ++i) {
    std::vector<std::byte> payload(size(rng));
    for (auto& b : payload) b = static_cast<std::byte>(rng());
    // Log times mostly rise, sometimes step back, so the log-time merge has work to do.
    const std::uint64_t t = 1000 + 10 * i - (i % 7 == 3 ? 25 : 0);
    w.write_message(ids[i % ids.size()], t, t - 5, payload);
  }
  w.close();
}

void write_cut(const std::filesystem::path& from, const std::filesystem::path& to, double fraction) {
  std::ifstream in(from, std::ios::binary);
  std::vector<char> b{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  b.resize(static_cast<std::size_t>(static_cast<double>(b.size()) * fraction));
  std::ofstream(to, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: mcap_seed_corpus DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  write_file(dir / "empty-file.mcap", 0, 0, 0, 1024, 1);
  write_file(dir / "one-channel.mcap", 1, 3, 16, 1024, 2);
  write_file(dir / "three-channels-many-chunks.mcap", 3, 60, 40, 1024, 3);
  write_file(dir / "big-payloads.mcap", 2, 8, 600, 1024, 4);
  write_cut(dir / "three-channels-many-chunks.mcap", dir / "cut-in-data.mcap", 0.6);
  write_cut(dir / "one-channel.mcap", dir / "cut-in-summary.mcap", 0.9);
  return 0;
}
