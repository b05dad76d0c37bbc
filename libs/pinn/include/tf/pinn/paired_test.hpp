#pragma once
// Paired comparison of two models trained on the same seeds (same initial weights and
// batch order): the per-seed differences d_k = metric(B, seed k) - metric(A, seed k).
//   difference: two-sided paired t-test at 5 %: |mean / se| > t_{0.975, n-1}
//   equivalence: TOST at 5 % (two one-sided t-tests) against a margin m declared
//                beforehand: (mean + m) / se > t_{0.95, n-1} and (mean - m) / se <
//                -t_{0.95, n-1}, i.e. the 90 % confidence interval of the mean
//                difference lies inside (-m, m).
// A comparison is decided when either test rejects: "B lower", "B higher", or
// "equivalent within m". Otherwise the seeds cannot tell, and more seeds are needed.
#include <cstddef>
#include <limits>
#include <span>

namespace tf::pinn {

/// Student's t quantiles for df degrees of freedom (df >= 1; for df > 30 the df = 30
/// value, slightly larger than the true one, so the tests stay conservative).
double student_t_975(std::size_t df);
double student_t_95(std::size_t df);

struct PairedTest {
  std::size_t n = 0;
  double mean = 0.0;            ///< mean of the differences
  double sd = std::numeric_limits<double>::quiet_NaN();              ///< sample sd (n - 1)
  double standard_error = std::numeric_limits<double>::quiet_NaN();  ///< sd / sqrt(n)
  double t = std::numeric_limits<double>::quiet_NaN();               ///< mean / se
  double t_critical_two_sided = std::numeric_limits<double>::quiet_NaN();  ///< t_{0.975, n-1}
  bool different = false;       ///< the paired t-test rejects a zero mean difference
  double margin = std::numeric_limits<double>::quiet_NaN();  ///< equivalence margin (NaN: no TOST)
  double t_lower = std::numeric_limits<double>::quiet_NaN();  ///< (mean + margin) / se
  double t_upper = std::numeric_limits<double>::quiet_NaN();  ///< (mean - margin) / se
  double t_critical_one_sided = std::numeric_limits<double>::quiet_NaN();  ///< t_{0.95, n-1}
  double ci90_low = std::numeric_limits<double>::quiet_NaN();   ///< mean -+ t_{0.95} se
  double ci90_high = std::numeric_limits<double>::quiet_NaN();
  bool equivalent = false;      ///< TOST: |difference| < margin shown
  bool decided() const { return different || equivalent; }
};

/// Both tests on the differences; margin <= 0 or NaN skips the TOST. Fewer than two
/// differences decide nothing. Identical differences (se = 0) count as different when
/// their mean is non-zero and as equivalent when |mean| < margin.
PairedTest paired_test(std::span<const double> differences, double margin);

}  // namespace tf::pinn
