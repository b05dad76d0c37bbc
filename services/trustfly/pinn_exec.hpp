#pragma once
// `trustfly model train --kind dnn|pinn` and `trustfly reproduce` run in `trustfly-pinn`
// (services/pinn), the executable that links libtorch, so `trustfly` stays free of it.
#include <filesystem>
#include <string>
#include <vector>

namespace tf::cli {

/// Where trustfly-pinn is looked for, given the trustfly binary's path: beside it
/// (installed: bin/trustfly-pinn), then in the build tree (build/services/pinn/).
std::vector<std::filesystem::path> pinn_executable_candidates(const std::filesystem::path& trustfly_path);

/// Replaces this process with `trustfly-pinn args...`. Returns only on failure, after
/// printing which paths were tried (exit code 127, as a shell does for a missing command).
int exec_pinn(const std::vector<std::string>& args);

}  // namespace tf::cli
