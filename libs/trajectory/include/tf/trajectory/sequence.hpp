#pragma once
// Composition in time: hover -> maneuver -> hover.
//
// Each entry starts at its absolute start time and is sampled in its own local time
// (t - start). If an entry has a blend duration T_b > 0, then for t in
// [start, start + T_b] the output is (1 - sigma) a + sigma b, where a is the previous
// entry (still sampled in its local time), b the new one and sigma the C^4 smooth step
// of (t - start) / T_b. All derivatives (to snap, yaw to its 2nd derivative) follow from
// Leibniz's rule; since sigma's derivatives 1..4 vanish at both ends of the window the
// composite is C^4 there whatever a and b are, as long as each is C^4 itself. Yaw is
// blended along the short way (the yaw difference is wrapped to (-pi, pi]).
//
// Attitude-only entries (flip) cannot be blended (rotation matrices are not averaged):
// they must have blend duration 0 and switch in and out hard, like the thesis's
// flip (4.6.2), which starts and ends at rest attitude.
//
// Entries that ended are sampled past their end: rest-to-rest pieces hold their final
// point, analytic ones keep following their formula. To leave a rest-to-rest piece
// whose end snap is non-zero (minimum snap) without a snap step, let the blend window
// close at that piece's end (SequenceBuilder::then_overlapping).
#include <array>
#include <memory>
#include <vector>

#include "tf/trajectory/trajectory.hpp"

namespace tf::trajectory {

struct SequenceEntry {
  std::shared_ptr<const Trajectory> trajectory;
  double start_time_s = 0.0;
  double blend_duration_s = 0.0;  ///< >= 0; ignored for the first entry
};

class TrajectorySequence final : public Trajectory {
 public:
  /// Entries sorted by strictly increasing start time, first at 0; every blend window
  /// must end before the next entry starts. Throws std::invalid_argument otherwise.
  explicit TrajectorySequence(std::vector<SequenceEntry> entries);

  ReferencePoint sample(double t_s) const override;
  double duration_s() const override;
  const std::vector<SequenceEntry>& entries() const { return entries_; }

 private:
  std::vector<SequenceEntry> entries_;
};

/// Builds a sequence entry by entry.
class SequenceBuilder {
 public:
  /// Appends `trajectory` starting when the previous one ends (its duration must be
  /// finite), blending over blend_duration_s.
  SequenceBuilder& then(std::shared_ptr<const Trajectory> trajectory, double blend_duration_s = 0.0);
  /// Appends `trajectory` starting blend_duration_s (> 0) before the previous one ends,
  /// so the blend window closes exactly at the previous entry's end. Use it to leave a
  /// rest-to-rest piece whose snap is not zero at its end (minimum snap): the window
  /// then ends where that piece is at rest and the new entry alone is followed.
  SequenceBuilder& then_overlapping(std::shared_ptr<const Trajectory> trajectory,
                                    double blend_duration_s);
  /// Appends `trajectory` starting at the absolute time start_time_s.
  SequenceBuilder& at(double start_time_s, std::shared_ptr<const Trajectory> trajectory,
                      double blend_duration_s = 0.0);
  /// End time of the last entry (infinity if it is open-ended, 0 if empty).
  double end_time_s() const;
  TrajectorySequence build() const;

 private:
  std::vector<SequenceEntry> entries_;
};

/// Blends two samples: (1 - sigma) a + sigma b with sigma's time derivatives given in
/// sigma_derivatives[0..4]. Both samples must be in kPosition mode.
ReferencePoint blend_references(const ReferencePoint& a, const ReferencePoint& b,
                                const std::array<double, 5>& sigma_derivatives);

}  // namespace tf::trajectory
