#include "validation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tf::disturbance::detail {

void fail(std::string_view field, std::string_view expected, double got) {
  std::ostringstream msg;
  msg << field << " must be " << expected << " (got " << got << ")";
  throw std::invalid_argument(msg.str());
}

void require_finite(std::string_view field, double value) {
  if (!std::isfinite(value)) fail(field, "finite", value);
}

void require_finite(std::string_view field, const Eigen::Vector3d& value) {
  for (Eigen::Index i = 0; i < 3; ++i) {
    if (!std::isfinite(value(i))) {
      fail(std::string(field) + "[" + std::to_string(i) + "]", "finite", value(i));
    }
  }
}

void require_positive(std::string_view field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) fail(field, "finite and > 0", value);
}

void require_non_negative(std::string_view field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) fail(field, "finite and >= 0", value);
}

void require_non_negative_or_inf(std::string_view field, double value) {
  if (!(value >= 0.0)) fail(field, ">= 0 (or +inf)", value);
}

void require_non_negative(std::string_view field, const Eigen::Vector3d& value) {
  for (Eigen::Index i = 0; i < 3; ++i) {
    require_non_negative(std::string(field) + "[" + std::to_string(i) + "]", value(i));
  }
}

void require_positive(std::string_view field, const Eigen::Vector3d& value) {
  for (Eigen::Index i = 0; i < 3; ++i) {
    require_positive(std::string(field) + "[" + std::to_string(i) + "]", value(i));
  }
}

}  // namespace tf::disturbance::detail
