#pragma once
// Running the trustfly CLI from tests: paths from the CTest environment, output captured.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../support/paths.hpp"
#include "../support/shell_command.hpp"
#include "csv.hpp"

namespace tf::testing {

/// A fresh directory for this test, removed by the caller's TearDown if wanted.
inline std::filesystem::path test_dir(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("tf-report-" + std::to_string(::getpid()) + "-" + test->name() + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs a shell command line, capturing stdout+stderr.
inline CommandResult run_command(const std::string& command) { return run_shell(command + " 2>&1"); }

inline std::string trustfly() { return binary_path("services/trustfly/trustfly") + " --log-level warn"; }

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace tf::testing
