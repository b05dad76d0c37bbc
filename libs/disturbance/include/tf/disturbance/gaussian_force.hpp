#pragma once
// Wind force as a sum of Gaussian pulses per NED axis, thesis (5.15)-(5.16):
//   g(a, mu, sigma)(t) = a exp(-(t - mu)^2 / (2 sigma^2)),  f_i(t) = sum_k g(a_k, mu_k, sigma_k)(t).
#include <array>
#include <vector>

#include "tf/disturbance/scenario_ranges.hpp"
#include "tf/disturbance/source.hpp"

namespace tf::disturbance {

/// (5.15): a exp(-(t - mu)^2 / (2 sigma^2)); sigma_s > 0.
[[nodiscard]] double gaussian_pulse(double amplitude, double mean_s, double sigma_s,
                                    double time_s);

struct GaussianPulse {
  double amplitude_N = 0.0;
  double mean_s = 0.0;
  double sigma_s = 1.0;  // > 0
};

/// One pulse of disturbances: {type: gaussian_force, pulses_ned: {x: [...], y, z}}.
inline constexpr params::Field<GaussianPulse> kGaussianPulseFields[] = {
    {"amplitude_N", "N", &GaussianPulse::amplitude_N, ranges::kForceN, "a in (5.15)", true},
    {"mean_s", "s", &GaussianPulse::mean_s, ranges::kPulseMeanS, "mu in (5.15)", true},
    {"sigma_s", "s", &GaussianPulse::sigma_s, ranges::kPulseSigmaS, "sigma in (5.15)", true},
};

struct GaussianForceParams {
  /// Pulses per NED axis (x, y, z), added up.
  std::array<std::vector<GaussianPulse>, 3> pulses_ned;
  void validate() const;
};

class GaussianForce final : public DisturbanceSource {
 public:
  explicit GaussianForce(const GaussianForceParams& params);
  [[nodiscard]] SourceOutput evaluate(double time_s,
                                      const dynamics::RigidBodyState& state) const override;
  [[nodiscard]] Eigen::Vector3d force_ned_N(double time_s) const;

 private:
  GaussianForceParams params_;
};

}  // namespace tf::disturbance
