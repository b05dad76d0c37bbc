#pragma once
// Range checks shared by the validate() functions of this library. Internal header.
// Field names are string_views so a passing check never allocates (step() uses them).
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace tf::dynamics::detail {

/// Throws std::invalid_argument("<field>: expected <range>, got <value>").
[[noreturn]] inline void fail_range(std::string_view field, std::string_view range, double value) {
  std::ostringstream msg;
  msg.precision(17);
  msg << field << ": expected " << range << ", got " << value;
  throw std::invalid_argument(msg.str());
}

/// value must be finite and lo < value <= hi.
inline void require_open_closed(std::string_view field, double value, double lo, double hi) {
  if (!std::isfinite(value) || !(value > lo) || !(value <= hi)) {
    std::ostringstream range;
    range << "a finite value in (" << lo << ", " << hi << "]";
    fail_range(field, range.str(), value);
  }
}

/// value must be finite and lo <= value <= hi.
inline void require_closed(std::string_view field, double value, double lo, double hi) {
  if (!std::isfinite(value) || !(value >= lo) || !(value <= hi)) {
    std::ostringstream range;
    range << "a finite value in [" << lo << ", " << hi << "]";
    fail_range(field, range.str(), value);
  }
}

/// Calls p.validate() (which throws on a bad field) and passes p on; lets constructors
/// validate parameter structs in their member-initialiser lists.
template <class Params>
Params validated(Params p) {
  p.validate();
  return p;
}

}  // namespace tf::dynamics::detail
