// The constant-memory run metrics the services keep instead of every step's record:
// exact sums (order-independent, checked against integer arithmetic), the tracking
// metrics accumulated in any order (bit-equal to tracking_metrics over the rows, close
// to an independent long-double computation) and the latency histogram's percentiles
// (within one bin of the sorted samples' order statistics).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "tf/sim/exact_sum.hpp"
#include "tf/sim/latency_histogram.hpp"
#include "tf/sim/run_record.hpp"
#include "tf/sim/tracking_accumulator.hpp"

namespace tf::sim {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ExactSum, EqualsIntegerArithmeticInAnyOrder) {
  // Multiples of 2^-40 below 2^12 (53-bit integers of 2^-40, exact as doubles): their
  // exact sum is an integer count of 2^-40, which int64 holds without overflow, and its
  // conversion to double is correctly rounded.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::int64_t> units(-(std::int64_t{1} << 52), std::int64_t{1} << 52);
  std::vector<std::int64_t> values(2000);
  std::int64_t exact_units = 0;
  for (auto& v : values) {
    v = units(rng) >> (rng() % 40);  // spread over many binades
    exact_units += v;
  }
  const double expected = std::ldexp(static_cast<double>(exact_units), -40);
  for (int shuffle = 0; shuffle < 5; ++shuffle) {
    ExactSum sum;
    for (auto v : values) sum.add(std::ldexp(static_cast<double>(v), -40));
    EXPECT_TRUE(same_bits(sum.value(), expected)) << sum.value() << " vs " << expected;
    std::shuffle(values.begin(), values.end(), rng);
  }
}

TEST(ExactSum, CancellationAndSpecialValues) {
  ExactSum s;
  for (double v : {1e100, 1.0, -1e100, 1e-100}) s.add(v);
  EXPECT_EQ(s.value(), 1.0 + 1e-100);  // rounds to 1.0; a naive sum gives 1e-100
  s.reset();
  EXPECT_EQ(s.value(), 0.0);
  s.add(1.0);
  s.add(INFINITY);
  EXPECT_EQ(s.value(), INFINITY);
  s.reset();
  s.add(1.7e308);
  s.add(1.7e308);
  EXPECT_EQ(s.value(), INFINITY);  // overflow of the sum
}

std::vector<StepRecord> random_rows(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> error_m(0.0, 0.3);
  std::vector<StepRecord> rows(n);
  for (std::size_t k = 0; k < n; ++k) {
    rows[k].step = k;
    rows[k].reference_position_ned_m = Eigen::Vector3d(std::sin(0.01 * double(k)), 2.0, -3.0);
    rows[k].truth.position_ned_m =
        rows[k].reference_position_ned_m + Eigen::Vector3d(error_m(rng), 0.1 * error_m(rng), 0.01 * error_m(rng));
  }
  return rows;
}

TEST(TrackingAccumulator, AnyOrderGivesTheBitsOfTheRowsAndMatchesAnIndependentSum) {
  const auto rows = random_rows(5000, 3);
  const TrackingMetrics batch = tracking_metrics(rows);
  // A prefix added after the rest (what the launcher does when it reconstructs states
  // published before its reader matched) and a reversed order.
  TrackingAccumulator late_prefix, reversed;
  for (std::size_t k = 40; k < rows.size(); ++k) late_prefix.add(rows[k]);
  for (std::size_t k = 0; k < 40; ++k) late_prefix.add(rows[k]);
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) reversed.add(*it);
  for (const TrackingAccumulator* acc : {&late_prefix, &reversed}) {
    const TrackingMetrics m = acc->metrics();
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_TRUE(same_bits(m.mae_m[i], batch.mae_m[i])) << i;
      EXPECT_TRUE(same_bits(m.rmse_m[i], batch.rmse_m[i])) << i;
    }
    EXPECT_TRUE(same_bits(m.max_error_m, batch.max_error_m));
    EXPECT_TRUE(same_bits(m.final_error_m, batch.final_error_m));
    EXPECT_EQ(m.samples, rows.size());
    EXPECT_EQ(acc->first_step(), 0u);
    EXPECT_EQ(acc->last_step(), rows.size() - 1);
  }
  // Independent: long double sums in step order.
  std::array<long double, 3> abs_sum{}, sq_sum{};
  double max_m = 0;
  for (const auto& r : rows) {
    const Eigen::Vector3d e = r.truth.position_ned_m - r.reference_position_ned_m;
    for (int i = 0; i < 3; ++i) {
      abs_sum[std::size_t(i)] += std::abs(static_cast<long double>(e[i]));
      sq_sum[std::size_t(i)] += static_cast<long double>(e[i]) * e[i];
    }
    max_m = std::max(max_m, e.norm());
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const double mae = static_cast<double>(abs_sum[i] / rows.size());
    const double rmse = static_cast<double>(std::sqrt(sq_sum[i] / rows.size()));
    EXPECT_NEAR(batch.mae_m[i], mae, 1e-15 * mae) << i;
    EXPECT_NEAR(batch.rmse_m[i], rmse, 1e-15 * rmse) << i;
  }
  EXPECT_EQ(batch.max_error_m, max_m);
  EXPECT_EQ(batch.final_error_m, (rows.back().truth.position_ned_m - rows.back().reference_position_ned_m).norm());
}

TEST(TrackingAccumulator, DivergedRunIsInfinite) {
  auto rows = random_rows(10, 4);
  rows[5].truth.position_ned_m.x() = NAN;
  const TrackingMetrics m = tracking_metrics(rows);
  EXPECT_FALSE(m.finite);
  EXPECT_EQ(m.mae_m[0], INFINITY);
  EXPECT_EQ(m.max_error_m, INFINITY);
  EXPECT_EQ(m.samples, 10u);
}

TEST(LatencyHistogram, PercentilesWithinOneBinOfTheSortedSamples) {
  std::mt19937_64 rng(11);
  std::lognormal_distribution<double> latency_s(std::log(40e-6), 0.6);
  LatencyHistogram h;
  std::vector<double> samples(60001);
  for (auto& s : samples) s = latency_s(rng);
  samples.back() = 0.05;  // beyond the 20 ms range: the max, exactly
  for (double s : samples) h.add(s);
  std::vector<double> sorted = samples;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const LatencySummary s = h.summary();
  const double bin_s = LatencyHistogramParams{}.bin_width_s;
  EXPECT_EQ(s.count, n);
  EXPECT_EQ(s.above_range, 1u);
  EXPECT_EQ(s.max_s, 0.05);
  const double p50 = sorted[n / 2], p99 = sorted[std::min(n - 1, n * 99 / 100)];
  EXPECT_GE(s.p50_s, p50 - 1e-12);
  EXPECT_LE(s.p50_s, p50 + bin_s);
  EXPECT_GE(s.p99_s, p99 - 1e-12);
  EXPECT_LE(s.p99_s, p99 + bin_s);
  h.reset();
  EXPECT_EQ(h.summary().count, 0u);
  EXPECT_EQ(h.summary().p99_s, 0.0);
}

TEST(LatencyHistogram, ParamsNameTheField) {
  LatencyHistogramParams p;
  p.bin_width_s = 0.0;
  try {
    p.validate();
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bin_width_s"), std::string::npos) << e.what();
  }
  p = {};
  p.range_s = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace tf::sim
