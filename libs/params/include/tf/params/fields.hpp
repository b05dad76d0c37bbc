#pragma once
// Parameter declarations: one row per parameter (key, unit, range, doc, member), written
// once next to the struct that holds it. The default is the member's initialiser (or
// what a preset or the vehicle gives, said in `default_doc`). Three readers use a row:
//   - the struct's validate() calls check_fields(), so a hand-built struct fails the way
//     a loaded one does ("<key>: expected a finite value in [lo, hi], got v");
//   - the YAML loader (tf/config/fields.hpp) reads the keys present into the struct and
//     checks the same range at the YAML node ("file:line:col: 'path.key': expected a
//     number in [lo, hi], got v");
//   - scripts/param-doc prints docs/parameters.md from the rows.
// The key is the YAML key, so a validate() message names what the user wrote.
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>

#include <Eigen/Core>

#include "tf/params/checks.hpp"

namespace tf::params {

/// The accepted interval of a number (of each element, for a vector). Values must also
/// be finite; an infinite end means "unbounded on that side".
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// "[0, 60]", "(0, 1]", "> 0", ">= 1", "" (any finite value).
  std::string bounds() const {
    std::ostringstream s;
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi) {
      s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    } else if (has_lo) {
      s << (lo_open ? "> " : ">= ") << lo;
    } else if (has_hi) {
      s << (hi_open ? "< " : "<= ") << hi;
    }
    return s.str();
  }
  /// What validate() says is expected, in the words of checks.hpp ("a finite value in
  /// [lo, hi]", "finite and > 0", "a finite value").
  std::string expected_value() const {
    const std::string b = bounds();
    if (b.empty()) return "a finite value";
    if (b[0] == '[' || b[0] == '(') return "a finite value in " + b;
    return "finite and " + b;
  }
  /// What the loader says is expected ("a number in [lo, hi]", "a number > 0"); with
  /// `what` "an integer": "an integer in [lo, hi]" (the words of require_int).
  std::string expected_number(std::string_view what = "a number") const {
    const std::string b = bounds();
    if (b.empty()) return std::string(what);
    return std::string(what) + ((b[0] == '[' || b[0] == '(') ? " in " : " ") + b;
  }
};

constexpr double kInf = std::numeric_limits<double>::infinity();
/// [lo, hi]
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
/// (lo, hi]
constexpr Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
/// >= lo
constexpr Range at_least(double lo) { return {lo, kInf, false, false}; }
/// > 0
constexpr Range positive() { return {0.0, kInf, true, false}; }
/// >= 0
constexpr Range non_negative() { return {0.0, kInf, false, false}; }
/// Any finite value.
constexpr Range finite() { return {}; }

/// A member of S that a row describes. Integers are range-checked like numbers and must
/// be whole; booleans and vectors of 3 (each element in the range) are also supported.
template <class S>
using Member = std::variant<double S::*, Eigen::Vector3d S::*, int S::*, std::uint32_t S::*, std::uint64_t S::*,
                            bool S::*>;

template <class S>
struct Field {
  std::string_view key;   ///< YAML key and validate() field name
  std::string_view unit;  ///< SI unit as in the key's suffix ("s", "kg m^2", "" dimensionless)
  Member<S> member;
  Range range{};
  std::string_view doc{};
  bool required = false;
  /// Where the default comes from when it is not the member's initialiser ("the vehicle",
  /// "Table 5.1"); empty: the initialiser, printed from a default-constructed S.
  std::string_view default_doc{};
};

template <class S>
using Fields = std::span<const Field<S>>;

/// Every field of s in its range, else std::invalid_argument("<prefix><key>: expected
/// <range>, got <value>"); a vector names the element ("<key>[1]"). Allocates only on
/// failure.
template <class S>
void check_fields(const S& s, Fields<S> fields, std::string_view prefix = {}) {
  for (const Field<S>& f : fields) {
    auto fail_at = [&](auto value, int index, bool integer) {
      std::string name = std::string(prefix) + std::string(f.key);
      if (index >= 0) name += "[" + std::to_string(index) + "]";
      fail_range(name, integer ? f.range.expected_number("an integer") : f.range.expected_value(), value);
    };
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(s.*member)>;
          const T& v = s.*member;
          if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
            for (int i = 0; i < 3; ++i)
              if (!f.range.contains(v(i))) fail_at(v(i), i, false);
          } else if constexpr (std::is_same_v<T, bool>) {
          } else if constexpr (std::is_same_v<T, double>) {
            if (!f.range.contains(v)) fail_at(v, -1, false);
          } else {
            if (!f.range.contains(static_cast<double>(v))) fail_at(v, -1, true);
          }
        },
        f.member);
  }
}

}  // namespace tf::params
