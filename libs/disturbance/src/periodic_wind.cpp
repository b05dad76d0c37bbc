#include "tf/disturbance/periodic_wind.hpp"

#include <cmath>
#include <numbers>

#include "validation.hpp"

namespace tf::disturbance {

void PeriodicWindParams::validate() const {
  params::check_fields<PeriodicWindParams>(*this, kPeriodicWindFields, "PeriodicWindParams.");
  if (!(direction_ned.norm() > 0.0)) {
    detail::fail("PeriodicWindParams.direction_ned", "a non-zero vector (norm > 0)",
                 direction_ned.norm());
  }
}

PeriodicWind::PeriodicWind(const PeriodicWindParams& params) : params_(params) {
  params_.validate();
  unit_direction_ned_ = params_.direction_ned.normalized();
}

double PeriodicWind::speed_mps(double time_s) const {
  return params_.mean_speed_mps +
         params_.amplitude_mps *
             std::sin(2.0 * std::numbers::pi * params_.frequency_hz * time_s + params_.phase_rad);
}

SourceOutput PeriodicWind::evaluate(double time_s,
                                    const dynamics::RigidBodyState& /*state*/) const {
  SourceOutput out;
  out.wind_velocity_ned_mps = speed_mps(time_s) * unit_direction_ned_;
  return out;
}

}  // namespace tf::disturbance
