#include "tf/disturbance/constant_wrench.hpp"

#include "validation.hpp"

namespace tf::disturbance {

void ConstantWrenchParams::validate() const {
  params::check_fields<ConstantWrenchParams>(*this, kConstantWrenchFields, "ConstantWrenchParams.");
}

ConstantWrench::ConstantWrench(const ConstantWrenchParams& params) : params_(params) {
  params_.validate();
}

SourceOutput ConstantWrench::evaluate(double /*time_s*/,
                                      const dynamics::RigidBodyState& /*state*/) const {
  SourceOutput out;
  out.force_ned_N = params_.force_ned_N;
  out.torque_body_Nm = params_.torque_body_Nm;
  return out;
}

}  // namespace tf::disturbance
