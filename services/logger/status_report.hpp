#pragma once
// What the logger says about itself: memory use (so that a long recording's growth can
// be told apart from fragmentation), the periodic status line, the closing per-topic
// summary and the --stats JSON file.
#include <chrono>
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "recorder.hpp"
#include "tf/service/service_runtime.hpp"

namespace tf::logger {

/// Peak and current resident set size of this process, in bytes (from /proc/self/status),
/// and glibc's heap accounting (mallinfo2), which tells growth apart: heap in use grows
/// with live allocations (ours or Cyclone's); heap free grows with fragmentation (freed
/// but not returned; malloc_trim gives it back); RSS beyond both is code, stacks, mapped
/// files and page cache of the output.
struct MemoryUse {
  std::uint64_t peak_rss_bytes = 0;
  std::uint64_t rss_bytes = 0;
  std::uint64_t rss_anon_bytes = 0;  ///< RssAnon: heap, stacks
  std::uint64_t rss_file_bytes = 0;  ///< RssFile: executable and shared libraries' pages
  std::uint64_t heap_in_use_bytes = 0;  ///< uordblks + hblkhd (mmapped blocks)
  std::uint64_t heap_free_bytes = 0;    ///< fordblks: free in the arenas
  std::uint64_t heap_arenas_bytes = 0;  ///< arena: sbrk'd + mmapped arena memory
};
MemoryUse memory_use();
/// Returns the heaps' free pages to the system (malloc_trim(0)); the RSS it saves.
std::int64_t trim_heap();

struct StatusOptions {
  double status_interval_s = 5.0;
  double trim_interval_s = 60.0;  ///< 0: never
};
/// --status-interval and --trim-interval.
void add_status_options(CLI::App& app, StatusOptions& options);

/// The status line every `status_interval_s` (also the heartbeat's progress: samples
/// recorded) and, every `trim_interval_s` (0: never), the heap's free pages returned to
/// the system, so that fragmentation (the chunk buffers, Cyclone's sample buffers) does
/// not read as growth.
class StatusReport {
 public:
  using Clock = std::chrono::steady_clock;
  StatusReport(const Recorder& recorder, service::Heartbeat& heartbeat, StatusOptions options,
               Clock::time_point started);
  /// Call after each poll.
  void tick(Clock::time_point now);
  /// The closing lines: each topic's counts, then the totals.
  void log_summary(const std::string& stop_reason, double wall_s) const;

 private:
  const Recorder& recorder_;
  service::Heartbeat& heartbeat_;
  StatusOptions options_;
  Clock::time_point last_status_;
  Clock::time_point last_trim_;
  std::int64_t trimmed_bytes_ = 0;  // RSS returned by trim_heap since the last status line
};

/// The --stats file: per-topic counts, gaps and losses, file size and memory use.
std::string stats_json(const Recorder& recorder, const std::string& stop_reason, double wall_s);

}  // namespace tf::logger
