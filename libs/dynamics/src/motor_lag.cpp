#include "tf/dynamics/motor_lag.hpp"

#include <algorithm>
#include <string>

#include "validation.hpp"

namespace tf::dynamics {

RotorSpeeds clamp_rotor_speed_command(const RotorParams& rotor, const RotorSpeeds& commanded_radps) {
  RotorSpeeds out;
  for (std::size_t i = 0; i < 4; ++i) {
    if (!std::isfinite(commanded_radps[i])) {
      detail::fail_range("commanded rotor_speed_radps[" + std::to_string(i) + "]", "a finite value",
                         commanded_radps[i]);
    }
    out[i] = std::clamp(commanded_radps[i], rotor.min_speed_radps, rotor.max_speed_radps);
  }
  return out;
}

bool rotor_command_in_range(const RotorParams& rotor, const RotorSpeeds& commanded_radps) {
  const double slack_radps = 1e-9 * rotor.max_speed_radps;
  for (const double w : commanded_radps) {
    if (!std::isfinite(w) || w < rotor.min_speed_radps - slack_radps || w > rotor.max_speed_radps + slack_radps)
      return false;
  }
  return true;
}

}  // namespace tf::dynamics
