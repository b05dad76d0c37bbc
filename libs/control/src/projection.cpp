#include "tf/control/projection.hpp"

#include <string>

#include "tf/params/checks.hpp"

namespace tf::control {

void BallProjectionParams::validate(const char* name) const {
  params::require_positive(std::string(name) + ".radius", radius);
  params::require_positive(std::string(name) + ".epsilon", epsilon);
}

}  // namespace tf::control
