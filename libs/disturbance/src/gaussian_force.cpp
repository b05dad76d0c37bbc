#include "tf/disturbance/gaussian_force.hpp"

#include <cmath>
#include <string>

#include "validation.hpp"

namespace tf::disturbance {

double gaussian_pulse(double amplitude, double mean_s, double sigma_s, double time_s) {
  const double z = (time_s - mean_s) / sigma_s;
  return amplitude * std::exp(-0.5 * z * z);
}

void GaussianForceParams::validate() const {
  for (std::size_t axis = 0; axis < 3; ++axis) {
    for (std::size_t k = 0; k < pulses_ned[axis].size(); ++k) {
      const std::string f = "GaussianForceParams.pulses_ned[" + std::to_string(axis) + "][" +
                            std::to_string(k) + "]";
      params::check_fields<GaussianPulse>(pulses_ned[axis][k], kGaussianPulseFields, f + ".");
    }
  }
}

GaussianForce::GaussianForce(const GaussianForceParams& params) : params_(params) {
  params_.validate();
}

Eigen::Vector3d GaussianForce::force_ned_N(double time_s) const {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (std::size_t axis = 0; axis < 3; ++axis) {
    for (const GaussianPulse& p : params_.pulses_ned[axis]) {
      f(static_cast<Eigen::Index>(axis)) += gaussian_pulse(p.amplitude_N, p.mean_s, p.sigma_s, time_s);
    }
  }
  return f;
}

SourceOutput GaussianForce::evaluate(double time_s,
                                     const dynamics::RigidBodyState& /*state*/) const {
  SourceOutput out;
  out.force_ned_N = force_ned_N(time_s);
  return out;
}

}  // namespace tf::disturbance
