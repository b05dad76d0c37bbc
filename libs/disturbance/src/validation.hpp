#pragma once
// This library's validate() checks are the shared ones (libs/params).
#include "tf/params/checks.hpp"

namespace tf::disturbance::detail {
using namespace tf::params;  // detail::require_closed(...) etc. resolve to tf::params
}  // namespace tf::disturbance::detail
