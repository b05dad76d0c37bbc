#pragma once
// Discrete gust acting through drag: the air velocity ramps from 0 to gust_ned_mps with
// a (1 - cos) profile of length ramp_time_s starting at start_time_s (the MIL-F-8785C
// discrete-gust shape; ramp_time_s = 0 gives a sharp step), holds for hold_time_s
// (may be +inf: a permanent step), then ramps back to 0 with the same profile.
#include "tf/disturbance/source.hpp"

namespace tf::disturbance {

struct StepGustParams {
  Eigen::Vector3d gust_ned_mps = Eigen::Vector3d(3.0, 0.0, 0.0);
  double start_time_s = 5.0;   // finite
  double ramp_time_s = 0.0;    // >= 0
  double hold_time_s = 2.0;    // >= 0, +inf allowed
  void validate() const;
};

class StepGust final : public DisturbanceSource {
 public:
  explicit StepGust(const StepGustParams& params);
  [[nodiscard]] SourceOutput evaluate(double time_s,
                                      const dynamics::RigidBodyState& state) const override;
  /// Gust envelope in [0, 1] at time_s.
  [[nodiscard]] double envelope(double time_s) const;

 private:
  StepGustParams params_;
};

}  // namespace tf::disturbance
