#pragma once
// Steady wind: a constant air-mass velocity, acting through drag.
#include "tf/disturbance/scenario_ranges.hpp"
#include "tf/disturbance/source.hpp"

namespace tf::disturbance {

struct ConstantWindParams {
  /// Velocity of the air mass in NED, m/s (the direction the wind blows towards).
  Eigen::Vector3d wind_ned_mps = Eigen::Vector3d::Zero();
  void validate() const;
};
/// disturbances: {type: constant_wind, ...}
inline constexpr params::Field<ConstantWindParams> kConstantWindFields[] = {
    {"wind_ned_mps", "m/s", &ConstantWindParams::wind_ned_mps, ranges::kAirSpeedMps, "wind velocity, NED", true},
};

class ConstantWind final : public DisturbanceSource {
 public:
  explicit ConstantWind(const ConstantWindParams& params);
  [[nodiscard]] SourceOutput evaluate(double time_s,
                                      const dynamics::RigidBodyState& state) const override;
  [[nodiscard]] const ConstantWindParams& params() const { return params_; }

 private:
  ConstantWindParams params_;
};

}  // namespace tf::disturbance
