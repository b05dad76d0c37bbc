#pragma once
// Wind force as a sum of Gaussian pulses per NED axis, thesis (5.15)-(5.16):
//   g(a, mu, sigma)(t) = a exp(-(t - mu)^2 / (2 sigma^2)),  f_i(t) = sum_k g(a_k, mu_k, sigma_k)(t).
#include <array>
#include <vector>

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
