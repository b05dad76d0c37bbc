#pragma once
#include <string_view>

namespace tf::core {
/// "trustfly <semver>", from the CMake project version.
std::string_view version_string();
}  // namespace tf::core
