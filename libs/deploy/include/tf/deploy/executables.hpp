#pragma once
// The service executables a manifest may name, and where the launcher finds them: in the
// same directory as the `trustfly` binary (an installed tree: bin/trustfly beside
// bin/trustfly-plant), or in the build tree (build/services/trustfly/trustfly beside
// build/services/plant/trustfly-plant). Nothing is looked up on $PATH, so a manifest
// always runs the binaries of the launcher's own build.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tf::deploy {

/// trustfly-plant, trustfly-disturbance, trustfly-controller, trustfly-learner, trustfly-logger,
/// trustfly-viewer.
const std::vector<std::string>& known_executables();
bool is_known_executable(std::string_view name);
/// The executable that owns simulation time (its end is the end of the run).
inline constexpr std::string_view kPlantExecutable = "trustfly-plant";
inline constexpr std::string_view kLoggerExecutable = "trustfly-logger";
inline constexpr std::string_view kControllerExecutable = "trustfly-controller";
inline constexpr std::string_view kViewerExecutable = "trustfly-viewer";
inline constexpr std::string_view kLearnerExecutable = "trustfly-learner";

/// The paths tried for `executable`, in order, given the launcher's own path:
///   1. <launcher dir>/<executable>                        (installed)
///   2. <build dir>/services/<short>/<executable>          (build tree; <build dir> is two
///      levels above the launcher, <short> the name without "trustfly-")
/// Throws std::invalid_argument for an unknown executable.
std::vector<std::filesystem::path> executable_candidates(std::string_view executable,
                                                         const std::filesystem::path& launcher_path);

/// The first candidate that is an executable regular file. Throws std::runtime_error
/// naming the executable and every path tried (e.g. when it was not built).
std::filesystem::path find_executable(std::string_view executable, const std::filesystem::path& launcher_path);

}  // namespace tf::deploy
