#pragma once
// One small interface for every reference generator (RotorPy-style role interface).
#include <limits>

#include "tf/trajectory/reference_point.hpp"

namespace tf::trajectory {

/// duration_s() of a trajectory that never ends.
inline constexpr double kOpenEnded = std::numeric_limits<double>::infinity();

/// A reference trajectory in its own local time t_s >= 0. Implementations are
/// immutable after construction, so sample() is const, thread-compatible and
/// allocation-free. Before t = 0 a trajectory returns its t = 0 sample, after
/// duration_s() its final sample with the derivatives of a vehicle at rest, unless the
/// trajectory is open-ended (duration_s() == +infinity).
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual ReferencePoint sample(double t_s) const = 0;
  virtual double duration_s() const = 0;

 protected:
  Trajectory() = default;
  Trajectory(const Trajectory&) = default;
  Trajectory& operator=(const Trajectory&) = default;
  Trajectory(Trajectory&&) = default;
  Trajectory& operator=(Trajectory&&) = default;
};

}  // namespace tf::trajectory
