#pragma once
// Dryden continuous turbulence (MIL-F-8785C), acting through drag as air velocity.
//
// Three independent components in turbulence axes (u along the horizontal mean-wind
// direction, v horizontal to its right, w down), each a forming filter driven by
// seeded white noise (see dryden_filters.hpp), advanced with an explicit dt by exact
// discretisation. The filter bandwidth beta = V / L uses the vehicle's speed relative
// to the mean wind (frozen-turbulence hypothesis), floored at min_airspeed_mps since
// the model is undefined in hover. The output is mean wind + turbulence, in NED.
//
// Scales (kLowAltitude, MIL-F-8785C below 1000 ft, h and L in feet):
//   L_w = h,  L_u = L_v = h / (0.177 + 0.000823 h)^1.2,
//   sigma_w = 0.1 W_20,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4,
// with W_20 the wind speed at 20 ft (6.1 m) and h the altitude above ground clamped to
// [min_altitude_m, 1000 ft]. kFixed takes sigma and L per axis directly (for example
// the medium/high-altitude form, L = 1750 ft = 533.4 m, sigma from the exceedance table).
// Rotational turbulence (p, q, r gusts) is not modelled.
#include <cstdint>
#include <random>

#include <Eigen/Core>

#include "tf/disturbance/scenario_ranges.hpp"
#include "tf/disturbance/source.hpp"

namespace tf::disturbance {

enum class DrydenScaleMode { kLowAltitude, kFixed };

struct DrydenScales {
  Eigen::Vector3d sigma_uvw_mps = Eigen::Vector3d::Ones();
  Eigen::Vector3d length_uvw_m = Eigen::Vector3d::Constant(533.4);
};

/// MIL-F-8785C low-altitude intensities and scale lengths (SI in and out).
[[nodiscard]] DrydenScales dryden_low_altitude_scales(double altitude_m,
                                                      double wind_speed_at_6m_mps);

struct DrydenParams {
  DrydenScaleMode mode = DrydenScaleMode::kLowAltitude;
  /// kLowAltitude: W_20, m/s; 7.7 m/s (15 kt) is "light", 15.4 (30 kt) "moderate",
  /// 23.2 (45 kt) "severe". >= 0.
  double wind_speed_at_6m_mps = 7.7;
  /// kFixed: intensities (>= 0) and scale lengths (> 0) per turbulence axis.
  DrydenScales fixed_scales;
  /// Mean wind, NED, m/s; added to the output. Its horizontal direction defines the
  /// u axis (north if it has no horizontal part).
  Eigen::Vector3d mean_wind_ned_mps = Eigen::Vector3d::Zero();
  double min_airspeed_mps = 1.0;  // > 0
  double min_altitude_m = 3.048;  // > 0, 10 ft: the low-altitude formulas need h > 0
  std::uint64_t seed = 1;
  void validate() const;
};

/// disturbances: {type: dryden, mode: low_altitude | fixed, ...}: these keys in both
/// modes (the seed comes from the run seed, sim::disturbance_seed), ...
inline constexpr params::Field<DrydenParams> kDrydenFields[] = {
    {"mean_wind_ned_mps", "m/s", &DrydenParams::mean_wind_ned_mps, ranges::kAirSpeedMps,
     "mean wind, NED (its horizontal direction is the u axis)"},
    {"min_airspeed_mps", "m/s", &DrydenParams::min_airspeed_mps, ranges::kDrydenMinAirspeedMps,
     "airspeed floor of the filters"},
    {"min_altitude_m", "m", &DrydenParams::min_altitude_m, ranges::kDrydenMinAltitudeM,
     "altitude floor of the low-altitude formulas"},
};
/// ... this one in low_altitude mode (MIL-F-8785C scales from the altitude) ...
inline constexpr params::Field<DrydenParams> kDrydenLowAltitudeFields[] = {
    {"wind_speed_at_6m_mps", "m/s", &DrydenParams::wind_speed_at_6m_mps, ranges::kDrydenW20Mps,
     "W_20 (7.7 light, 15.4 moderate, 23.2 severe)", true},
};
/// ... and these in fixed mode.
inline constexpr params::Field<DrydenScales> kDrydenFixedScaleFields[] = {
    {"sigma_uvw_mps", "m/s", &DrydenScales::sigma_uvw_mps, ranges::kDrydenSigmaMps,
     "turbulence intensity per axis", true},
    {"length_uvw_m", "m", &DrydenScales::length_uvw_m, ranges::kDrydenLengthM, "scale length per axis", true},
};

class DrydenTurbulence final : public DisturbanceSource {
 public:
  explicit DrydenTurbulence(const DrydenParams& params);

  /// Mean wind + turbulence, NED, for the current filter state; sigma follows the
  /// altitude in `state` (kLowAltitude).
  [[nodiscard]] SourceOutput evaluate(double time_s,
                                      const dynamics::RigidBodyState& state) const override;
  /// One exact step of length dt_s > 0 with beta = V / L from `state`.
  void advance(double dt_s, const dynamics::RigidBodyState& state) override;
  /// Restarts the noise stream and redraws the filter state from its stationary
  /// distribution (so the output is stationary from t = 0).
  void reseed(std::uint64_t seed) override;

  /// Turbulence only (no mean wind), in turbulence axes u, v, w, m/s.
  [[nodiscard]] Eigen::Vector3d turbulence_uvw_mps(const dynamics::RigidBodyState& state) const;
  /// Columns: u, v, w axes in NED.
  [[nodiscard]] const Eigen::Matrix3d& ned_from_turbulence_axes() const { return ned_from_uvw_; }
  [[nodiscard]] DrydenScales scales(const dynamics::RigidBodyState& state) const;
  [[nodiscard]] double airspeed_mps(const dynamics::RigidBodyState& state) const;

 private:
  DrydenParams params_;
  Eigen::Matrix3d ned_from_uvw_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double xi_u_ = 0.0;                            // first-order state
  Eigen::Vector2d xi_v_ = Eigen::Vector2d::Zero();  // second-order states
  Eigen::Vector2d xi_w_ = Eigen::Vector2d::Zero();
};

}  // namespace tf::disturbance
