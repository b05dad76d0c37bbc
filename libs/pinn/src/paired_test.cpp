#include "tf/pinn/paired_test.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace tf::pinn {
namespace {

// Quantiles of Student's t, df = 1..30, to three decimals (the printed tables; checked
// against the regularised incomplete beta in pinn_test).
constexpr std::array<double, 30> kT975 = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                          2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                          2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
constexpr std::array<double, 30> kT95 = {6.314, 2.920, 2.353, 2.132, 2.015, 1.943, 1.895, 1.860, 1.833, 1.812,
                                         1.796, 1.782, 1.771, 1.761, 1.753, 1.746, 1.740, 1.734, 1.729, 1.725,
                                         1.721, 1.717, 1.714, 1.711, 1.708, 1.706, 1.703, 1.701, 1.699, 1.697};

double lookup(const std::array<double, 30>& table, std::size_t df) {
  if (df == 0) throw std::invalid_argument("student t quantile: df must be >= 1");
  return table[std::min<std::size_t>(df, table.size()) - 1];
}

}  // namespace

double student_t_975(std::size_t df) { return lookup(kT975, df); }
double student_t_95(std::size_t df) { return lookup(kT95, df); }

PairedTest paired_test(std::span<const double> differences, double margin) {
  PairedTest r;
  r.n = differences.size();
  if (r.n == 0) return r;
  for (double x : differences) r.mean += x / static_cast<double>(r.n);
  const bool tost = margin > 0.0;  // false for NaN too
  if (tost) r.margin = margin;
  if (r.n < 2) return r;
  double var = 0.0;
  for (double x : differences) var += (x - r.mean) * (x - r.mean) / static_cast<double>(r.n - 1);
  r.sd = std::sqrt(var);
  r.standard_error = r.sd / std::sqrt(static_cast<double>(r.n));
  const std::size_t df = r.n - 1;
  r.t_critical_two_sided = student_t_975(df);
  r.t_critical_one_sided = student_t_95(df);
  r.ci90_low = r.mean - r.t_critical_one_sided * r.standard_error;
  r.ci90_high = r.mean + r.t_critical_one_sided * r.standard_error;
  const auto ratio = [&](double numerator) {
    if (r.standard_error > 0.0) return numerator / r.standard_error;
    return numerator == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), numerator);
  };
  r.t = ratio(r.mean);
  r.different = std::abs(r.t) > r.t_critical_two_sided;
  if (tost) {
    r.t_lower = ratio(r.mean + margin);
    r.t_upper = ratio(r.mean - margin);
    r.equivalent = r.t_lower > r.t_critical_one_sided && r.t_upper < -r.t_critical_one_sided;
  }
  return r;
}

}  // namespace tf::pinn
