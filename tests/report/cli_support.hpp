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

namespace tf::testing {

inline std::string source_path(const std::string& rel) {
  return std::string(std::getenv("TRUSTFLY_SOURCE_DIR")) + "/" + rel;
}
inline std::string binary_path(const std::string& rel) {
  return std::string(std::getenv("TRUSTFLY_BINARY_DIR")) + "/" + rel;
}

/// A fresh directory for this test, removed by the caller's TearDown if wanted.
inline std::filesystem::path test_dir(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("tf-report-" + std::to_string(::getpid()) + "-" + test->name() + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr
};

/// Runs a shell command line, capturing stdout+stderr.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) r.output += buffer;
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

inline std::string trustfly() { return binary_path("services/trustfly/trustfly") + " --log-level warn"; }

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A CSV written by sim::write_csv: header names -> column, rows as doubles.
struct Csv {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& name) const {
    const auto it = column.find(name);
    if (it == column.end()) {
      ADD_FAILURE() << "no CSV column " << name;
      return 0.0;
    }
    return rows.at(row).at(it->second);
  }
};

inline Csv read_csv(const std::filesystem::path& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::istringstream header(line);
  std::string name;
  for (std::size_t i = 0; std::getline(header, name, ','); ++i) csv.column[name] = i;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

}  // namespace tf::testing
