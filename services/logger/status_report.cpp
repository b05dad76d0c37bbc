#include "status_report.hpp"

#include <malloc.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "tf/core/json_text.hpp"

namespace tf::logger {
namespace {
double seconds_between(StatusReport::Clock::time_point a, StatusReport::Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
double mb(std::uint64_t bytes) { return static_cast<double>(bytes) / 1e6; }
}  // namespace

MemoryUse memory_use() {
  MemoryUse m;
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string key;
    std::uint64_t kib = 0;
    fields >> key >> kib;
    if (key == "VmHWM:") m.peak_rss_bytes = kib * 1024;
    if (key == "VmRSS:") m.rss_bytes = kib * 1024;
    if (key == "RssAnon:") m.rss_anon_bytes = kib * 1024;
    if (key == "RssFile:") m.rss_file_bytes = kib * 1024;
  }
  const struct mallinfo2 heap = ::mallinfo2();
  m.heap_in_use_bytes = heap.uordblks + heap.hblkhd;
  m.heap_free_bytes = heap.fordblks;
  m.heap_arenas_bytes = heap.arena;
  return m;
}

std::int64_t trim_heap() {
  const auto before = memory_use().rss_bytes;
  ::malloc_trim(0);
  return static_cast<std::int64_t>(before) - static_cast<std::int64_t>(memory_use().rss_bytes);
}

void add_status_options(CLI::App& app, StatusOptions& options) {
  app.add_option("--status-interval", options.status_interval_s, "log counts and memory (RSS, heap) this often, s")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--trim-interval", options.trim_interval_s, "return free heap pages to the system this often, s (0: never)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
}

StatusReport::StatusReport(const Recorder& recorder, service::Heartbeat& heartbeat, StatusOptions options,
                           Clock::time_point started)
    : recorder_(recorder), heartbeat_(heartbeat), options_(options), last_status_(started), last_trim_(started) {}

void StatusReport::tick(Clock::time_point now) {
  if (options_.trim_interval_s > 0 && seconds_between(last_trim_, now) >= options_.trim_interval_s) {
    last_trim_ = now;
    trimmed_bytes_ += trim_heap();
  }
  if (seconds_between(last_status_, now) < options_.status_interval_s) return;
  last_status_ = now;
  const auto m = memory_use();
  spdlog::info(
      "{} samples, {:.1f} MB written, RSS {:.2f} MB (peak {:.2f}; anonymous {:.2f}, file-backed {:.2f}), heap in "
      "use {:.2f} MB, heap free {:.2f} MB, chunk index spilled {:.1f} kB, trimmed {:.2f} MB",
      recorder_.total_samples(), mb(recorder_.writer().bytes_written()), mb(m.rss_bytes), mb(m.peak_rss_bytes),
      mb(m.rss_anon_bytes), mb(m.rss_file_bytes), mb(m.heap_in_use_bytes), mb(m.heap_free_bytes),
      static_cast<double>(recorder_.writer().chunk_index_bytes()) / 1e3, static_cast<double>(trimmed_bytes_) / 1e6);
  trimmed_bytes_ = 0;
  heartbeat_.set_progress(recorder_.total_samples(), 0.0);
}

void StatusReport::log_summary(const std::string& stop_reason, double wall_s) const {
  std::uint64_t gaps = 0, lost = 0;
  for (const auto& [spec, c] : recorder_.counters()) {
    spdlog::info("  {:<46} {:>9} samples {:>11} bytes  gaps {} (missing {})  lost {}", spec->name, c.samples, c.bytes,
                 c.gaps, c.missing_steps, c.lost_by_dds);
    gaps += c.gaps;
    lost += c.lost_by_dds;
  }
  spdlog::info("stopped ({}): {} samples in {:.2f} s, {} bytes to {}, peak RSS {:.1f} MB, {} gap(s), {} lost",
               stop_reason, recorder_.total_samples(), wall_s, recorder_.writer().bytes_written(),
               recorder_.writer().path().string(), mb(memory_use().peak_rss_bytes), gaps, lost);
}

std::string stats_json(const Recorder& recorder, const std::string& stop_reason, double wall_s) {
  const auto memory = memory_use();
  core::Json topics = core::Json::array();
  for (const auto& [spec, c] : recorder.counters())
    topics.push_back({{"topic", spec->name},
                      {"samples", c.samples},
                      {"bytes", c.bytes},
                      {"writers", c.writers_seen},
                      {"gaps", c.gaps},
                      {"missing_steps", c.missing_steps},
                      {"lost_by_dds", c.lost_by_dds},
                      {"writers_forgotten", c.writers_forgotten}});
  return core::json_text({{"file", recorder.writer().path().string()},
                          {"stop_reason", stop_reason},
                          {"wall_s", wall_s},
                          {"samples", recorder.total_samples()},
                          {"file_bytes", recorder.writer().bytes_written()},
                          {"peak_rss_bytes", memory.peak_rss_bytes},
                          {"rss_bytes", memory.rss_bytes},
                          {"rss_anon_bytes", memory.rss_anon_bytes},
                          {"rss_file_bytes", memory.rss_file_bytes},
                          {"heap_in_use_bytes", memory.heap_in_use_bytes},
                          {"heap_free_bytes", memory.heap_free_bytes},
                          {"chunk_index_spill_bytes", recorder.writer().chunk_index_bytes()},
                          {"topics", std::move(topics)}});
}

}  // namespace tf::logger
