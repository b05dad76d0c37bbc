#pragma once
// A real-time `trustfly up` flight with a viewer, for the tests that watch it with
// Node.js clients (live_view_test, viewer_page_test): scratch directory, child processes
// with their output in files, the port the viewer listens on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../support/child_process.hpp"
#include "../support/paths.hpp"
#include "../support/scratch_dir.hpp"

namespace tf::testing {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

/// `argv` with stdout and stderr to files `<name>.out` and `<name>.err` in `dir`.
inline std::unique_ptr<ChildProcess> start(const std::vector<std::string>& argv, const fs::path& dir, const std::string& name,
                                    const std::string& cwd = ".") {
  std::vector<std::string> args{"/bin/sh", "-c",
                                "cd \"" + cwd + "\" && exec \"$0\" \"$@\" >" + (dir / (name + ".out")).string() +
                                    " 2>" + (dir / (name + ".err")).string()};
  args.insert(args.end(), argv.begin(), argv.end());
  return std::make_unique<ChildProcess>(args);
}

/// The port the viewer wrote to its --port-file, once it exists (0 if the run ended first).
inline int wait_for_port(const fs::path& file, ChildProcess& up) {
  for (int i = 0; i < 3000; ++i) {
    if (fs::exists(file)) return std::stoi(read_file(file));
    if (up.wait(0ms)) return 0;
    std::this_thread::sleep_for(20ms);
  }
  return 0;
}

inline void require_node_packages() {
  const std::string node_dir = source_path("tests/node");
  ASSERT_TRUE(fs::exists(node_dir + "/node_modules/@foxglove/ws-protocol/package.json") &&
              fs::exists(node_dir + "/node_modules/ws/package.json"))
      << "tests/node/node_modules is missing: run scripts/install-node-deps (npm ci from package-lock.json)";
}


/// The manifest of a real-time hover flight at 500 Hz: the state -> command path at
/// SCHED_FIFO on core 0 (as deploy/realtime-500hz.yaml), disturbance, logger and a viewer
/// (extra args `viewer_args`, port written to `port_file`) on core 1; the plant starts
/// once the logger and the viewer are ready.
inline std::string flight_manifest(std::uint32_t domain, const fs::path& port_file, const std::string& viewer_args) {
  std::ostringstream m;
  m << "domain: " << domain << "\nmode: realtime\nscenario: " << source_path("configs/scenarios/hover.yaml")
    << "\nservices:\n"
       "  disturbance: {executable: trustfly-disturbance, cpu: [1], priority: {fifo: 30}}\n"
       "  controller: {executable: trustfly-controller, cpu: [0], priority: {fifo: 40}}\n"
       "  logger: {executable: trustfly-logger, cpu: [1]}\n"
       "  viewer:\n"
       "    executable: trustfly-viewer\n"
       "    cpu: [1]\n"
       "    args: [--port, \"0\", --port-file, "
    << port_file << (viewer_args.empty() ? "" : ", ") << viewer_args
    << "]\n"
       "  plant: {executable: trustfly-plant, cpu: [0], priority: {fifo: 50}, after: [disturbance, logger, viewer]}\n";
  return m.str();
}

}  // namespace tf::testing
