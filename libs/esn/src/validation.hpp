#pragma once
// Range checks shared by the validate() functions of this library. Internal header.
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace tf::esn::detail {

/// Throws std::invalid_argument("<field>: expected <range>, got <value>").
template <typename T>
[[noreturn]] void fail_range(std::string_view field, std::string_view range, const T& value) {
  std::ostringstream msg;
  msg.precision(17);
  msg << field << ": expected " << range << ", got " << value;
  throw std::invalid_argument(msg.str());
}

/// Finite and lo < value <= hi.
inline void require_open_closed(std::string_view field, double value, double lo, double hi) {
  if (!std::isfinite(value) || !(value > lo) || !(value <= hi)) {
    std::ostringstream range;
    range << "a finite value in (" << lo << ", " << hi << "]";
    fail_range(field, range.str(), value);
  }
}

/// Finite and lo <= value <= hi.
inline void require_closed(std::string_view field, double value, double lo, double hi) {
  if (!std::isfinite(value) || !(value >= lo) || !(value <= hi)) {
    std::ostringstream range;
    range << "a finite value in [" << lo << ", " << hi << "]";
    fail_range(field, range.str(), value);
  }
}

/// lo <= value <= hi for integers.
inline void require_int(std::string_view field, std::int64_t value, std::int64_t lo, std::int64_t hi) {
  if (value < lo || value > hi) {
    std::ostringstream range;
    range << "an integer in [" << lo << ", " << hi << "]";
    fail_range(field, range.str(), value);
  }
}

}  // namespace tf::esn::detail
