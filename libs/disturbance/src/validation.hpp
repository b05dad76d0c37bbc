#pragma once
// Helpers for the validate() methods: each throws std::invalid_argument naming the
// field and the expected range (private header).
#include <string_view>

#include <Eigen/Core>

namespace tf::disturbance::detail {

[[noreturn]] void fail(std::string_view field, std::string_view expected, double got);
void require_finite(std::string_view field, double value);
void require_finite(std::string_view field, const Eigen::Vector3d& value);
void require_positive(std::string_view field, double value);       // finite, > 0
void require_non_negative(std::string_view field, double value);   // finite, >= 0
/// >= 0 and not NaN; +infinity allowed (for "forever" durations / "no cap" limits).
void require_non_negative_or_inf(std::string_view field, double value);
void require_non_negative(std::string_view field, const Eigen::Vector3d& value);
void require_positive(std::string_view field, const Eigen::Vector3d& value);

}  // namespace tf::disturbance::detail
