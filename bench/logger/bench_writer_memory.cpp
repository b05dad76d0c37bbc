// bench_writer_memory: what the MCAP writer keeps in memory per chunk, without DDS.
// Writes --chunks chunks (each closed by flush(), as the logger's 1 s flush does) of
// --messages-per-chunk messages over --channels channels, and prints glibc's heap in use
// (mallinfo2: uordblks + hblkhd) at every tenth of the run and after close(), with the
// slope in bytes per chunk. A writer whose summary grows in memory shows ~ the size of a
// ChunkIndex per chunk; the spilling writer shows ~0. An hour of the logger at 10,000
// samples/s is ~10,000 chunks (1 MiB each), so bytes/chunk x 10,000 = growth per hour.
// Usage: bench_writer_memory [--chunks N] [--channels C] [--messages-per-chunk M] [--dir DIR]
#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tf/mcap/writer.hpp"

namespace {

std::uint64_t heap_in_use() {
  const struct mallinfo2 m = ::mallinfo2();
  return m.uordblks + m.hblkhd;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t chunks = 10000, channels = 5, per_chunk = 50;
  std::filesystem::path dir = std::filesystem::temp_directory_path();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--chunks") chunks = std::stoull(argv[i + 1]);
    else if (a == "--channels") channels = std::stoull(argv[i + 1]);
    else if (a == "--messages-per-chunk") per_chunk = std::stoull(argv[i + 1]);
    else if (a == "--dir") dir = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: bench_writer_memory [--chunks N] [--channels C] [--messages-per-chunk M] [--dir DIR]\n");
      return 2;
    }
  }
  if (chunks < 10 || channels < 1 || channels > 1000 || per_chunk < 1) {
    std::fprintf(stderr, "bench_writer_memory: expected --chunks >= 10, --channels 1..1000, --messages-per-chunk >= 1\n");
    return 2;
  }
  const auto path = dir / ("bench-writer-memory-" + std::to_string(::getpid()) + ".mcap");
  const std::vector<std::byte> payload(200, std::byte{0x2a});  // about a VehicleState sample
  std::uint64_t at_tenth = 0, first_tenth_chunk = 0;
  {
    tf::mcap::Writer writer(path);
    std::vector<std::uint16_t> ids;
    const std::uint16_t schema = writer.add_schema("bench", "omgidl", payload);
    for (std::uint64_t c = 0; c < channels; ++c)
      ids.push_back(writer.add_channel(schema, "bench/" + std::to_string(c), "cdr", {}));
    std::uint64_t t_ns = 0;
    std::printf("%10s %16s\n", "chunks", "heap in use B");
    for (std::uint64_t k = 1; k <= chunks; ++k) {
      for (std::uint64_t m = 0; m < per_chunk; ++m) {
        t_ns += 100000;
        writer.write_message(ids[m % channels], t_ns, t_ns, payload);
      }
      writer.flush();
      if (k % (chunks / 10) == 0) {
        const std::uint64_t heap = heap_in_use();
        std::printf("%10llu %16llu\n", static_cast<unsigned long long>(k), static_cast<unsigned long long>(heap));
        if (at_tenth == 0) {
          at_tenth = heap;
          first_tenth_chunk = k;
        } else if (k == chunks) {
          std::printf("slope: %.1f bytes of heap per chunk (chunks %llu..%llu); x 10,000 chunks = %.2f MB\n",
                      static_cast<double>(static_cast<std::int64_t>(heap - at_tenth)) /
                          static_cast<double>(k - first_tenth_chunk),
                      static_cast<unsigned long long>(first_tenth_chunk), static_cast<unsigned long long>(k),
                      static_cast<double>(static_cast<std::int64_t>(heap - at_tenth)) /
                          static_cast<double>(k - first_tenth_chunk) * 1e4 / 1e6);
        }
      }
    }
    writer.close();
    const struct mallinfo2 m = ::mallinfo2();
    std::printf("after close: heap in use %llu B, heap arenas %llu B (the close-time summary's peak stays in the arena)\n",
                static_cast<unsigned long long>(heap_in_use()), static_cast<unsigned long long>(m.arena));
  }
  std::filesystem::remove(path);
  return 0;
}
