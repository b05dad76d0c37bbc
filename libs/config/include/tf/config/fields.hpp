#pragma once
// YAML -> a struct through its parameter declarations (tf/params/fields.hpp): the keys
// present replace the struct's values, each checked against its declared range at the
// YAML node; absent optional keys keep the struct's value (its default), absent required
// keys are an error. The range is the one validate() checks, so the two cannot drift.
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tf/config/yaml_node.hpp"
#include "tf/params/fields.hpp"

namespace tf::config {

/// The keys of `fields`, e.g. to pass to Node::expect_keys with a section's other keys.
template <class S>
std::vector<std::string> field_keys(params::Fields<S> fields, std::initializer_list<std::string_view> more = {}) {
  std::vector<std::string> keys;
  for (const auto& f : fields) keys.emplace_back(f.key);
  for (const auto k : more) keys.emplace_back(k);
  return keys;
}

/// Appends the keys of `fields` to `keys`.
template <class S>
void add_field_keys(std::vector<std::string>& keys, params::Fields<S> fields) {
  for (const auto& f : fields) keys.emplace_back(f.key);
}

/// One number at `node` (a scalar) checked against `range`; `integer` also requires a
/// whole number.
inline double number_in(const Node& node, const params::Range& range, bool integer = false) {
  const double v = node.as<double>();
  if (!range.contains(v) || (integer && v != std::floor(v))) {
    std::ostringstream msg;
    // The value as written: the stream's 6 digits can round it into the range's words
    // (1000.0000001 "got 1000" beside [0, 1000]; 4294967296 "got 4.29497e+09").
    msg << "expected " << range.expected_number(integer ? "an integer" : "a number") << ", got "
        << node.yaml().Scalar();
    node.fail(msg.str());
  }
  return v;
}

/// Reads every key of `fields` present in `node` (a mapping) into `s`. Does not check for
/// unknown keys (the caller knows the section's other keys) and does not call validate().
template <class S>
void read_fields(const Node& node, params::Fields<S> fields, S& s) {
  for (const auto& f : fields) {
    if (!node.has(f.key)) {
      if (f.required) node.child(f.key);  // throws "required key is missing"
      continue;
    }
    const Node c = node.child(f.key);
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(s.*member)>;
          if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
            node.numbers(f.key, 3);  // a sequence of exactly 3 numbers
            const auto elements = c.elements();
            for (int i = 0; i < 3; ++i) (s.*member)(i) = number_in(elements[static_cast<std::size_t>(i)], f.range);
          } else if constexpr (std::is_same_v<T, bool>) {
            s.*member = c.as<bool>();
          } else if constexpr (std::is_same_v<T, std::uint64_t>) {
            const auto v = c.as<std::uint64_t>();
            if (!f.range.contains(static_cast<double>(v))) number_in(c, f.range, true);
            s.*member = v;
          } else if constexpr (std::is_same_v<T, double>) {
            s.*member = number_in(c, f.range);
          } else {
            s.*member = static_cast<T>(number_in(c, f.range, true));
          }
        },
        f.member);
  }
}

/// Runs s.validate() and re-reports its std::invalid_argument at `node`.
template <class S>
void validate_at(const Node& node, const S& s) {
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
}

}  // namespace tf::config
