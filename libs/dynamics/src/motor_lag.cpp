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

}  // namespace tf::dynamics
