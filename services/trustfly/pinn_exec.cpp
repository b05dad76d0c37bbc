#include "pinn_exec.hpp"

#include <unistd.h>

#include <cstdio>

#include "exec_program.hpp"

namespace tf::cli {

std::vector<std::filesystem::path> pinn_executable_candidates(const std::filesystem::path& trustfly_path) {
  const auto dir = trustfly_path.parent_path();
  // build/services/trustfly/trustfly -> build/services/pinn/trustfly-pinn
  return {dir / "trustfly-pinn", dir.parent_path() / "pinn" / "trustfly-pinn"};
}

int exec_pinn(const std::vector<std::string>& args) {
  const auto self = self_executable();
  if (!self) return 127;
  std::string tried;
  for (const auto& candidate : pinn_executable_candidates(*self)) {
    tried += "\n  " + candidate.lexically_normal().string();
    if (::access(candidate.c_str(), X_OK) != 0) continue;
    return exec_program(candidate, args);
  }
  std::fprintf(stderr,
               "trustfly: error: this command runs in trustfly-pinn (the executable that links libtorch), which was "
               "not found (was it built? e.g. ninja trustfly-pinn); tried:%s\n",
               tried.c_str());
  return 127;
}

}  // namespace tf::cli
