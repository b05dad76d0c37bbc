#pragma once
// What a configuration loader says when it refuses its input.
#include <functional>
#include <string>

#include "tf/config/yaml_node.hpp"

namespace tf::testing {

/// The message of the config::ConfigError that `f` throws, or "(no error)" if it throws
/// none (any other exception propagates and fails the test).
inline std::string config_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace tf::testing
