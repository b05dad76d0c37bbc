#pragma once
// Per-axis sinusoidal lumped force (NED) and torque (body):
//   value_i(t) = offset_i + amplitude_i sin(2 pi frequency_i t + phase_i).
// Thesis 5.6.3 uses tau_a = [2 sin(2 pi t), -2 sin(2 pi t), 0] N m (amplitude [2,-2,0],
// 1 Hz, zero phase).
#include "tf/disturbance/scenario_ranges.hpp"
#include "tf/disturbance/source.hpp"

namespace tf::disturbance {

/// Three independent sinusoids with an offset, evaluated element-wise.
struct Sinusoid3 {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();
  Eigen::Vector3d frequency_hz = Eigen::Vector3d::Zero();  // >= 0
  Eigen::Vector3d phase_rad = Eigen::Vector3d::Zero();
  [[nodiscard]] Eigen::Vector3d value(double time_s) const;
  /// `field` prefixes error messages, e.g. "SinusoidalWrenchParams.torque_body_Nm";
  /// `fields` is kSinusoidForceFields or kSinusoidTorqueFields.
  void validate(std::string_view field, params::Fields<Sinusoid3> fields) const;
};

/// disturbances: {type: sinusoidal_wrench, force_ned_N: {...}, torque_body_Nm: {...}}
/// (at least one of the two); offset and amplitude in the unit of the enclosing key.
inline constexpr params::Field<Sinusoid3> kSinusoidForceFields[] = {
    {"offset", "N", &Sinusoid3::offset, ranges::kForceN, "per-axis offset"},
    {"amplitude", "N", &Sinusoid3::amplitude, ranges::kForceN, "per-axis amplitude", true},
    {"frequency_hz", "Hz", &Sinusoid3::frequency_hz, ranges::kFrequencyHz, "per-axis frequency", true},
    {"phase_rad", "rad", &Sinusoid3::phase_rad, ranges::kPhaseRad, "per-axis phase"},
};
inline constexpr params::Field<Sinusoid3> kSinusoidTorqueFields[] = {
    {"offset", "N m", &Sinusoid3::offset, ranges::kTorqueNm, "per-axis offset"},
    {"amplitude", "N m", &Sinusoid3::amplitude, ranges::kTorqueNm, "per-axis amplitude", true},
    {"frequency_hz", "Hz", &Sinusoid3::frequency_hz, ranges::kFrequencyHz, "per-axis frequency", true},
    {"phase_rad", "rad", &Sinusoid3::phase_rad, ranges::kPhaseRad, "per-axis phase"},
};

struct SinusoidalWrenchParams {
  Sinusoid3 force_ned_N;
  Sinusoid3 torque_body_Nm;
  void validate() const;
};

class SinusoidalWrench final : public DisturbanceSource {
 public:
  explicit SinusoidalWrench(const SinusoidalWrenchParams& params);
  [[nodiscard]] SourceOutput evaluate(double time_s,
                                      const dynamics::RigidBodyState& state) const override;

 private:
  SinusoidalWrenchParams params_;
};

}  // namespace tf::disturbance
