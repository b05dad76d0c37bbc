#pragma once
// Percentiles of a stream of durations (loop latency, wake-up jitter) in constant memory:
// a fixed histogram of 1 us bins allocated once, so a real-time loop can record every
// step of a run of any length without growing. Percentiles are the upper edge of the bin
// that holds the sample of rank floor(n/2) (p50) or min(n-1, floor(99 n/100)) (p99) of the
// sorted samples, capped at the exact maximum: at most one bin width above the exact
// order statistic.
#include <cstdint>
#include <vector>

namespace tf::sim {

struct LatencySummary {
  double p50_s = 0, p99_s = 0, max_s = 0;
  std::uint64_t count = 0;
  std::uint64_t above_range = 0;  ///< samples beyond the histogram (their percentile is the max)
};

struct LatencyHistogramParams {
  double bin_width_s = 1e-6;
  double range_s = 0.02;  ///< samples above this fall in one overflow bin
  /// Throws std::invalid_argument naming the field: bin_width_s in (0, range_s], at most
  /// 10^7 bins.
  void validate() const;
};

class LatencyHistogram {
 public:
  explicit LatencyHistogram(const LatencyHistogramParams& params = {});
  /// Negative samples count in the first bin. Does not allocate.
  void add(double sample_s);
  LatencySummary summary() const;
  std::uint64_t count() const { return count_; }
  void reset();

 private:
  double quantile(std::uint64_t rank) const;
  LatencyHistogramParams params_;
  std::vector<std::uint32_t> bins_;  ///< last one: above range_s
  std::uint64_t count_ = 0;
  double max_s_ = 0.0;
};

}  // namespace tf::sim
