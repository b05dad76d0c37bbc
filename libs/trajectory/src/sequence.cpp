// Time composition with C^4 blending, see sequence.hpp.
#include "tf/trajectory/sequence.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "tf/trajectory/smooth_step.hpp"

namespace tf::trajectory {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle difference to (-pi, pi].
double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * kPi);  // in [-pi, pi]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

/// Binomial coefficients C(n, k) for n <= 4.
constexpr double kBinomial[5][5] = {
    {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};

}  // namespace

ReferencePoint blend_references(const ReferencePoint& a, const ReferencePoint& b,
                                const std::array<double, 5>& sigma) {
  if (a.mode != ReferenceMode::kPosition || b.mode != ReferenceMode::kPosition) {
    throw std::invalid_argument("blend_references: attitude-only references cannot be blended");
  }
  // q = a + sigma (b - a); q^(n) = a^(n) + sum_k C(n, k) sigma^(k) (b - a)^(n - k).
  ReferencePoint out = b;
  for (int n = 0; n < kPositionDerivatives; ++n) {
    Eigen::Vector3d q = a.position_derivative(n);
    for (int k = 0; k <= n; ++k) {
      q += kBinomial[n][k] * sigma[static_cast<std::size_t>(k)] *
           (b.position_derivative(n - k) - a.position_derivative(n - k));
    }
    out.position_derivative(n) = q;
  }
  // Yaw: the 0th-order difference is wrapped so the blend turns the short way.
  for (int n = 0; n < kYawDerivatives; ++n) {
    double q = a.yaw_derivative(n);
    for (int k = 0; k <= n; ++k) {
      const int m = n - k;
      const double diff =
          m == 0 ? wrap_pi(b.yaw_rad - a.yaw_rad) : b.yaw_derivative(m) - a.yaw_derivative(m);
      q += kBinomial[n][k] * sigma[static_cast<std::size_t>(k)] * diff;
    }
    out.yaw_derivative(n) = q;
  }
  return out;
}

TrajectorySequence::TrajectorySequence(std::vector<SequenceEntry> entries)
    : entries_(std::move(entries)) {
  if (entries_.empty()) {
    throw std::invalid_argument("TrajectorySequence: needs at least one entry");
  }
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const SequenceEntry& e = entries_[i];
    const std::string where = "TrajectorySequence entry " + std::to_string(i) + ": ";
    if (!e.trajectory) {
      throw std::invalid_argument(where + "trajectory is null");
    }
    if (!std::isfinite(e.start_time_s)) {
      throw std::invalid_argument(where + "start_time_s must be finite");
    }
    if (!(e.blend_duration_s >= 0.0) || !std::isfinite(e.blend_duration_s)) {
      throw std::invalid_argument(where + "blend_duration_s must be finite and >= 0");
    }
    if (i == 0) {
      if (e.start_time_s != 0.0) {
        throw std::invalid_argument(where + "the first entry must start at 0 s");
      }
      continue;
    }
    const SequenceEntry& prev = entries_[i - 1];
    if (!(e.start_time_s > prev.start_time_s + prev.blend_duration_s)) {
      throw std::invalid_argument(where + "start_time_s must come after the previous entry's "
                                          "start plus its blend window");
    }
    if (e.blend_duration_s > 0.0) {
      const bool a_attitude = prev.trajectory->sample(e.start_time_s - prev.start_time_s).mode ==
                              ReferenceMode::kAttitude;
      const bool b_attitude = e.trajectory->sample(0.0).mode == ReferenceMode::kAttitude;
      if (a_attitude || b_attitude) {
        throw std::invalid_argument(where +
                                    "attitude-only trajectories need blend_duration_s = 0");
      }
    }
  }
}

ReferencePoint TrajectorySequence::sample(double t_s) const {
  // Last entry whose start is <= t (entries are few; a linear scan is cheapest).
  std::size_t k = 0;
  while (k + 1 < entries_.size() && entries_[k + 1].start_time_s <= t_s) {
    ++k;
  }
  const SequenceEntry& e = entries_[k];
  const double local_t = t_s - e.start_time_s;
  if (k == 0 || e.blend_duration_s <= 0.0 || local_t >= e.blend_duration_s) {
    return e.trajectory->sample(local_t);
  }
  const SequenceEntry& prev = entries_[k - 1];
  const ReferencePoint a = prev.trajectory->sample(t_s - prev.start_time_s);
  const ReferencePoint b = e.trajectory->sample(local_t);
  return blend_references(a, b, smooth_step_c4_in_time(t_s, e.start_time_s, e.blend_duration_s));
}

double TrajectorySequence::duration_s() const {
  return entries_.back().start_time_s + entries_.back().trajectory->duration_s();
}

SequenceBuilder& SequenceBuilder::then(std::shared_ptr<const Trajectory> trajectory,
                                       double blend_duration_s) {
  const double start = end_time_s();
  if (!std::isfinite(start)) {
    throw std::invalid_argument(
        "SequenceBuilder::then: the previous trajectory is open-ended; use at()");
  }
  return at(start, std::move(trajectory), blend_duration_s);
}

SequenceBuilder& SequenceBuilder::then_overlapping(std::shared_ptr<const Trajectory> trajectory,
                                                   double blend_duration_s) {
  if (!(blend_duration_s > 0.0)) {
    throw std::invalid_argument("SequenceBuilder::then_overlapping: blend_duration_s must be > 0");
  }
  const double end = end_time_s();
  if (!std::isfinite(end)) {
    throw std::invalid_argument(
        "SequenceBuilder::then_overlapping: the previous trajectory is open-ended; use at()");
  }
  return at(end - blend_duration_s, std::move(trajectory), blend_duration_s);
}

SequenceBuilder& SequenceBuilder::at(double start_time_s, std::shared_ptr<const Trajectory> trajectory,
                                     double blend_duration_s) {
  entries_.push_back({std::move(trajectory), start_time_s, blend_duration_s});
  return *this;
}

double SequenceBuilder::end_time_s() const {
  if (entries_.empty()) {
    return 0.0;
  }
  return entries_.back().start_time_s + entries_.back().trajectory->duration_s();
}

TrajectorySequence SequenceBuilder::build() const { return TrajectorySequence(entries_); }

}  // namespace tf::trajectory
