#include "tf/control/projection.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tf::control {

void BallProjectionParams::validate(const char* name) const {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument(std::string(name) + ".radius: expected finite > 0, got " +
                                std::to_string(radius));
  }
  if (!(epsilon > 0.0) || !std::isfinite(epsilon)) {
    throw std::invalid_argument(std::string(name) + ".epsilon: expected finite > 0, got " +
                                std::to_string(epsilon));
  }
}

}  // namespace tf::control
