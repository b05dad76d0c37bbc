#pragma once
// A scratch directory for one test (removed at the end) and reading a file whole: what the
// multi-process tests use for manifests, child output and recordings.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tf::testing {

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// <temp>/tf-<tag>-<pid>, emptied on construction and removed on destruction.
struct Scratch {
  explicit Scratch(const std::string& tag)
      : dir(std::filesystem::temp_directory_path() / ("tf-" + tag + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
  std::filesystem::path dir;
};

}  // namespace tf::testing
