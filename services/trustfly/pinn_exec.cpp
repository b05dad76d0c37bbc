#include "pinn_exec.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace tf::cli {

std::vector<std::filesystem::path> pinn_executable_candidates(const std::filesystem::path& trustfly_path) {
  const auto dir = trustfly_path.parent_path();
  // build/services/trustfly/trustfly -> build/services/pinn/trustfly-pinn
  return {dir / "trustfly-pinn", dir.parent_path() / "pinn" / "trustfly-pinn"};
}

int exec_pinn(const std::vector<std::string>& args) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::fprintf(stderr, "trustfly: error: cannot find the trustfly executable (/proc/self/exe): %s\n",
                 ec.message().c_str());
    return 127;
  }
  std::string tried;
  for (const auto& candidate : pinn_executable_candidates(self)) {
    tried += "\n  " + candidate.lexically_normal().string();
    if (::access(candidate.c_str(), X_OK) != 0) continue;
    std::vector<std::string> storage{candidate.string()};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    std::fflush(nullptr);
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "trustfly: error: cannot run %s: %s\n", argv[0], std::strerror(errno));
    return 127;
  }
  std::fprintf(stderr,
               "trustfly: error: this command runs in trustfly-pinn (the executable that links libtorch), which was "
               "not found (was it built? e.g. ninja trustfly-pinn); tried:%s\n",
               tried.c_str());
  return 127;
}

}  // namespace tf::cli
