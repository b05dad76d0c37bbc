#pragma once
// Paths of the source and build trees, from the environment CTest gives every test
// (trustfly_test in cmake/TrustflyTargets.cmake sets both).
#include <cstdlib>
#include <string>

namespace tf::testing {

/// `rel` below the source tree (TRUSTFLY_SOURCE_DIR).
inline std::string source_path(const std::string& rel) {
  return std::string(std::getenv("TRUSTFLY_SOURCE_DIR")) + "/" + rel;
}
/// `rel` below the build tree (TRUSTFLY_BINARY_DIR).
inline std::string binary_path(const std::string& rel) {
  return std::string(std::getenv("TRUSTFLY_BINARY_DIR")) + "/" + rel;
}

}  // namespace tf::testing
