#pragma once
// Discrete gust acting through drag: the air velocity ramps from 0 to gust_ned_mps with
// a (1 - cos) profile of length ramp_time_s starting at start_time_s (the MIL-F-8785C
// discrete-gust shape; ramp_time_s = 0 gives a sharp step), holds for hold_time_s
// (may be +inf: a permanent step), then ramps back to 0 with the same profile.
#include "tf/disturbance/scenario_ranges.hpp"
#include "tf/disturbance/source.hpp"

namespace tf::disturbance {

struct StepGustParams {
  Eigen::Vector3d gust_ned_mps = Eigen::Vector3d(3.0, 0.0, 0.0);
  double start_time_s = 5.0;   // finite
  double ramp_time_s = 0.0;    // >= 0
  double hold_time_s = 2.0;    // >= 0, +inf allowed
  void validate() const;
};
/// disturbances: {type: step_gust, ...}; also hold_time_s, in [0, 86400] s or `forever`
/// (+inf in the struct).
inline constexpr params::Field<StepGustParams> kStepGustFields[] = {
    {"gust_ned_mps", "m/s", &StepGustParams::gust_ned_mps, ranges::kAirSpeedMps, "gust wind, NED", true},
    {"start_time_s", "s", &StepGustParams::start_time_s, ranges::kTimeS, "when the ramp starts", true},
    {"ramp_time_s", "s", &StepGustParams::ramp_time_s, ranges::kDurationS, "linear ramp up (and down)"},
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
