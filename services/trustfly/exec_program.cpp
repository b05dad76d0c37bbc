#include "exec_program.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace tf::cli {

std::optional<std::filesystem::path> self_executable() {
  std::error_code ec;
  auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::fprintf(stderr, "trustfly: error: cannot find the trustfly executable (/proc/self/exe): %s\n",
                 ec.message().c_str());
    return std::nullopt;
  }
  return self;
}

int exec_program(const std::filesystem::path& program, const std::vector<std::string>& args) {
  std::vector<std::string> storage{program.string()};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  ::execv(argv[0], argv.data());
  std::fprintf(stderr, "trustfly: error: cannot run %s: %s\n", argv[0], std::strerror(errno));
  return 127;
}

}  // namespace tf::cli
