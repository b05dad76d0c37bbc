#include "tf/sim/latency_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tf::sim {

void LatencyHistogramParams::validate() const {
  if (!(range_s > 0.0) || !std::isfinite(range_s))
    throw std::invalid_argument("LatencyHistogramParams.range_s: expected a positive finite duration, got " +
                                std::to_string(range_s));
  if (!(bin_width_s > 0.0) || bin_width_s > range_s)
    throw std::invalid_argument("LatencyHistogramParams.bin_width_s: expected a value in (0, range_s = " +
                                std::to_string(range_s) + "], got " + std::to_string(bin_width_s));
  if (range_s / bin_width_s > 1e7)
    throw std::invalid_argument("LatencyHistogramParams.bin_width_s: range_s / bin_width_s must be at most 1e7 bins");
}

LatencyHistogram::LatencyHistogram(const LatencyHistogramParams& params) : params_(params) {
  params_.validate();
  bins_.assign(static_cast<std::size_t>(std::ceil(params_.range_s / params_.bin_width_s)) + 1, 0u);
}

void LatencyHistogram::add(double sample_s) {
  const std::size_t overflow = bins_.size() - 1;
  std::size_t bin = overflow;
  if (!(sample_s > 0.0)) {
    bin = 0;
  } else if (sample_s < params_.range_s) {
    bin = std::min(overflow - 1, static_cast<std::size_t>(sample_s / params_.bin_width_s));
  }
  ++bins_[bin];
  ++count_;
  if (count_ == 1 || sample_s > max_s_) max_s_ = sample_s;
}

double LatencyHistogram::quantile(std::uint64_t rank) const {
  std::uint64_t below = 0;
  for (std::size_t b = 0; b + 1 < bins_.size(); ++b) {
    below += bins_[b];
    if (below > rank) return std::min(max_s_, static_cast<double>(b + 1) * params_.bin_width_s);
  }
  return max_s_;  // in the overflow bin
}

LatencySummary LatencyHistogram::summary() const {
  LatencySummary s;
  s.count = count_;
  s.above_range = bins_.back();
  if (count_ == 0) return s;
  s.p50_s = quantile(count_ / 2);
  s.p99_s = quantile(std::min(count_ - 1, count_ * 99 / 100));
  s.max_s = max_s_;
  return s;
}

void LatencyHistogram::reset() {
  std::fill(bins_.begin(), bins_.end(), 0u);
  count_ = 0;
  max_s_ = 0.0;
}

}  // namespace tf::sim
