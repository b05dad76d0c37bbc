#include "tf/deploy/executables.hpp"

#include <unistd.h>

#include <algorithm>
#include <stdexcept>

namespace tf::deploy {

const std::vector<std::string>& known_executables() {
  static const std::vector<std::string> names{"trustfly-plant",   "trustfly-disturbance", "trustfly-controller",
                                              "trustfly-learner", "trustfly-logger",      "trustfly-viewer",
                                              "trustfly-estimator"};
  return names;
}

bool is_known_executable(std::string_view name) {
  const auto& names = known_executables();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::vector<std::filesystem::path> executable_candidates(std::string_view executable,
                                                         const std::filesystem::path& launcher_path) {
  if (!is_known_executable(executable))
    throw std::invalid_argument("unknown service executable '" + std::string(executable) + "'");
  constexpr std::string_view prefix = "trustfly-";
  const std::string short_name(executable.substr(prefix.size()));
  const std::filesystem::path dir = launcher_path.parent_path();
  const std::filesystem::path build_dir = dir.parent_path().parent_path();
  return {dir / std::string(executable), build_dir / "services" / short_name / std::string(executable)};
}

std::filesystem::path find_executable(std::string_view executable, const std::filesystem::path& launcher_path) {
  std::string tried;
  for (const auto& candidate : executable_candidates(executable, launcher_path)) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    tried += "\n  " + candidate.lexically_normal().string();
  }
  throw std::runtime_error("cannot find the service executable '" + std::string(executable) +
                           "' (was it built? e.g. ninja " + std::string(executable) + "); tried:" + tried);
}

}  // namespace tf::deploy
