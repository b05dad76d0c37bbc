#include "tf/disturbance/constant_wind.hpp"

#include "validation.hpp"

namespace tf::disturbance {

void ConstantWindParams::validate() const {
  params::check_fields<ConstantWindParams>(*this, kConstantWindFields, "ConstantWindParams.");
}

ConstantWind::ConstantWind(const ConstantWindParams& params) : params_(params) {
  params_.validate();
}

SourceOutput ConstantWind::evaluate(double /*time_s*/,
                                    const dynamics::RigidBodyState& /*state*/) const {
  SourceOutput out;
  out.wind_velocity_ned_mps = params_.wind_ned_mps;
  return out;
}

}  // namespace tf::disturbance
