#pragma once
// Exactly rounded, order-independent sum of doubles in constant memory (Shewchuk's
// non-overlapping partials, as Python's math.fsum). The tracking metrics are sums over
// every step of a run; with an exact sum a service that adds the states as they arrive
// (the launcher adds states 0..s-1 after s..N when it reconstructs a prefix) gets the
// same bits as the embedded runner, which adds them in step order, without keeping
// the states.
#include <array>
#include <cstddef>

namespace tf::sim {

class ExactSum {
 public:
  void add(double x);
  /// The sum of everything added, correctly rounded (inf/NaN when one was added or the
  /// sum overflows).
  double value() const;
  void reset() { *this = ExactSum{}; }

 private:
  // Partials are non-overlapping and ordered by magnitude. Sums of physical quantities
  // need a handful (values within a few dozen binades); should the array ever fill,
  // the two smallest are merged, which rounds below 2^-53 of the second-smallest
  // partial, i.e. far below the last bit of the sum. Fixed size: no allocation.
  static constexpr std::size_t kCapacity = 64;
  std::array<double, kCapacity> partials_{};
  std::size_t count_ = 0;
  double special_ = 0.0;  ///< sum of the non-finite terms and of overflowed partial sums
};

}  // namespace tf::sim
