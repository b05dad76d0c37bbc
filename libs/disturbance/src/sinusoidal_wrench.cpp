#include "tf/disturbance/sinusoidal_wrench.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "validation.hpp"

namespace tf::disturbance {

Eigen::Vector3d Sinusoid3::value(double time_s) const {
  Eigen::Vector3d v;
  for (Eigen::Index i = 0; i < 3; ++i) {
    v(i) = offset(i) +
           amplitude(i) * std::sin(2.0 * std::numbers::pi * frequency_hz(i) * time_s + phase_rad(i));
  }
  return v;
}

void Sinusoid3::validate(std::string_view field, params::Fields<Sinusoid3> fields) const {
  params::check_fields<Sinusoid3>(*this, fields, std::string(field) + ".");
}

void SinusoidalWrenchParams::validate() const {
  force_ned_N.validate("SinusoidalWrenchParams.force_ned_N", kSinusoidForceFields);
  torque_body_Nm.validate("SinusoidalWrenchParams.torque_body_Nm", kSinusoidTorqueFields);
}

SinusoidalWrench::SinusoidalWrench(const SinusoidalWrenchParams& params) : params_(params) {
  params_.validate();
}

SourceOutput SinusoidalWrench::evaluate(double time_s,
                                        const dynamics::RigidBodyState& /*state*/) const {
  SourceOutput out;
  out.force_ned_N = params_.force_ned_N.value(time_s);
  out.torque_body_Nm = params_.torque_body_Nm.value(time_s);
  return out;
}

}  // namespace tf::disturbance
