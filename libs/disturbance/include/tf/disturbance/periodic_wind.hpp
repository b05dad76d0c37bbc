#pragma once
// Periodic wind of thesis Fig. 3.6: speed v(t) = mean + amplitude sin(2 pi f t + phase)
// along a fixed NED direction, acting through drag (air velocity). The thesis profile
// is v = 2.5 sin(pi t / 5) + 2.5 m/s "in the forward direction" (the defaults below:
// f = 0.1 Hz, direction north).
#include "tf/disturbance/scenario_ranges.hpp"
#include "tf/disturbance/source.hpp"

namespace tf::disturbance {

struct PeriodicWindParams {
  /// Direction the wind blows towards, NED; normalised by the source (norm > 0).
  Eigen::Vector3d direction_ned = Eigen::Vector3d::UnitX();
  double mean_speed_mps = 2.5;
  double amplitude_mps = 2.5;  // any sign
  double frequency_hz = 0.1;   // pi t / 5  <=>  2 pi (0.1 Hz) t;  >= 0
  double phase_rad = 0.0;
  void validate() const;
};
/// disturbances: {type: periodic_wind, ...}; the direction must not be zero.
/// Wind = direction / |direction| (mean + amplitude sin(2 pi f t + phase)).
inline constexpr params::Field<PeriodicWindParams> kPeriodicWindFields[] = {
    {"direction_ned", "-", &PeriodicWindParams::direction_ned, ranges::kDirection, "wind direction, NED (normalised)",
     true},
    {"mean_speed_mps", "m/s", &PeriodicWindParams::mean_speed_mps, ranges::kAirSpeedMps, "mean speed", true},
    {"amplitude_mps", "m/s", &PeriodicWindParams::amplitude_mps, ranges::kAirSpeedMps, "amplitude (any sign)", true},
    {"frequency_hz", "Hz", &PeriodicWindParams::frequency_hz, ranges::kFrequencyHz, "frequency", true},
    {"phase_rad", "rad", &PeriodicWindParams::phase_rad, ranges::kPhaseRad, "phase"},
};

class PeriodicWind final : public DisturbanceSource {
 public:
  explicit PeriodicWind(const PeriodicWindParams& params);
  [[nodiscard]] SourceOutput evaluate(double time_s,
                                      const dynamics::RigidBodyState& state) const override;
  /// Signed wind speed along the direction at time_s, m/s.
  [[nodiscard]] double speed_mps(double time_s) const;

 private:
  PeriodicWindParams params_;
  Eigen::Vector3d unit_direction_ned_;
};

}  // namespace tf::disturbance
