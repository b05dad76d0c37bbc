#include "tf/esn/quadrotor_io.hpp"

#include <cmath>
#include <stdexcept>

#include "tf/math/so3.hpp"

namespace tf::esn {

void encode_input(const StateSample& state, Eigen::Ref<Eigen::VectorXd> input) {
  if (input.size() != kQuadrotorInputCount) {
    throw std::invalid_argument("encode_input: input must have size kQuadrotorInputCount (10)");
  }
  input(0) = state.position_ned_m.z();
  input.segment<3>(1) = state.velocity_ned_mps;
  input.segment<3>(4) = math::euler_zyx_from_rotation(state.R_ned_from_body);
  input.segment<3>(7) = state.angular_velocity_body_radps;
}

bool all_finite(const StateSample& state) {
  return state.position_ned_m.allFinite() && state.velocity_ned_mps.allFinite() &&
         state.R_ned_from_body.allFinite() && state.angular_velocity_body_radps.allFinite() &&
         state.acceleration_ned_mps2.allFinite();
}

bool all_finite(const AppliedWrench& wrench) {
  return std::isfinite(wrench.thrust_N) && wrench.torque_body_Nm.allFinite();
}

}  // namespace tf::esn
