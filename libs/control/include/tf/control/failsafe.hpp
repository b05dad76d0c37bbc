#pragma once
// What the controller flies when its input stream fails (a missed deadline on the
// measured state): first level attitude at hover thrust, then a slow descent to the
// ground. Expressed as a reference that replaces the trajectory, so any control law
// flies it. Pure: the caller supplies time and the last known state.
#include <optional>

#include "tf/dynamics/types.hpp"
#include "tf/trajectory/reference_point.hpp"

namespace tf::control {

struct FailsafeParams {
  /// How long to hold level attitude at hover thrust before descending, s.
  double level_duration_s = 1.0;
  /// Descent speed, m/s (> 0), down to the ground plane z = 0.
  double descent_speed_mps = 0.5;
  /// How long the input must be back on time before the failsafe ends, s.
  double recovery_s = 0.5;

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

enum class FailsafePhase { kInactive, kLevel, kDescent };

class Failsafe {
 public:
  explicit Failsafe(const FailsafeParams& params);

  /// The input failed at time_s with this last known state: enter (or stay in) failsafe.
  void trigger(double time_s, const dynamics::RigidBodyState& last_state);
  /// An on-time input arrived at time_s; ends the failsafe after params.recovery_s of them.
  void input_on_time(double time_s);

  FailsafePhase phase(double time_s) const;
  bool active() const { return entered_at_s_.has_value(); }
  /// The reference to fly now (only meaningful while active()).
  trajectory::ReferencePoint reference(double time_s) const;

 private:
  FailsafeParams params_;
  std::optional<double> entered_at_s_;
  std::optional<double> on_time_since_s_;
  dynamics::RigidBodyState entry_state_;
};

}  // namespace tf::control
