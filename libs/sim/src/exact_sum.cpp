#include "tf/sim/exact_sum.hpp"

#include <cmath>

namespace tf::sim {

void ExactSum::add(double x) {
  if (!std::isfinite(x)) {
    special_ += x;
    return;
  }
  if (count_ == kCapacity) {  // never seen in practice; see kCapacity
    partials_[1] += partials_[0];
    for (std::size_t j = 1; j < count_; ++j) partials_[j - 1] = partials_[j];
    --count_;
  }
  // Shewchuk's GROW-EXPANSION with zero elimination: two-sum x into each partial,
  // keep the non-zero round-off terms, carry the high part on.
  std::size_t kept = 0;
  for (std::size_t j = 0; j < count_; ++j) {
    double y = partials_[j];
    if (std::abs(x) < std::abs(y)) std::swap(x, y);
    const double hi = x + y;
    const double lo = y - (hi - x);
    if (lo != 0.0) partials_[kept++] = lo;
    x = hi;
  }
  if (!std::isfinite(x)) {  // the running sum overflowed
    special_ += x;
    count_ = 0;
    return;
  }
  partials_[kept++] = x;  // kept <= count_ + 1 <= kCapacity
  count_ = kept;
}

double ExactSum::value() const {
  if (special_ != 0.0 || std::isnan(special_)) return special_;
  if (count_ == 0) return 0.0;
  // Add the partials from the largest down until the addition is inexact, then correct
  // the rounding of a half-way case (math.fsum's final step).
  std::size_t n = count_ - 1;
  double hi = partials_[n];
  double lo = 0.0;
  while (n > 0) {
    const double x = hi;
    const double y = partials_[--n];
    hi = x + y;
    const double yr = hi - x;
    lo = y - yr;
    if (lo != 0.0) break;
  }
  if (n > 0 && ((lo < 0.0 && partials_[n - 1] < 0.0) || (lo > 0.0 && partials_[n - 1] > 0.0))) {
    const double y = lo * 2.0;
    const double x = hi + y;
    const double yr = x - hi;
    if (y == yr) hi = x;
  }
  return hi;
}

}  // namespace tf::sim
