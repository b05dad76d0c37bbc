#pragma once
// Child processes whose output a multi-process test reads afterwards: argv run through
// /bin/sh with stdout and stderr in <dir>/<name>.out and <dir>/<name>.err, optionally
// pinned to cores with taskset, and trustfly's services in lockstep by their argv.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "paths.hpp"

namespace tf::testing {

/// `argv` with its stdout and stderr in dir/name.out and dir/name.err; on the cores
/// `cpus` ("0", "1", "0,1") when not empty.
inline std::vector<std::string> logged_argv(const std::filesystem::path& dir, const std::string& name,
                                            const std::string& cpus, const std::vector<std::string>& argv) {
  const std::string pin = cpus.empty() ? "" : "/usr/bin/taskset -c " + cpus + " ";
  std::vector<std::string> args{"/bin/sh", "-c",
                                "exec " + pin + "\"$0\" \"$@\" >" + (dir / (name + ".out")).string() + " 2>" +
                                    (dir / (name + ".err")).string()};
  args.insert(args.end(), argv.begin(), argv.end());
  return args;
}

/// Runs `argv` logged as `name` in `dir` to its end; its exit code, or nothing if it was
/// still running after `timeout` (it is then killed).
inline std::optional<int> run_logged(const std::filesystem::path& dir, const std::string& name,
                                     const std::vector<std::string>& argv, std::chrono::milliseconds timeout) {
  ChildProcess p(logged_argv(dir, name, "", argv));
  return p.wait(timeout);
}

/// trustfly-<name> on `scenario` (below the source tree) for `duration_s` in lockstep on
/// `domain`, followed by `extra`.
inline std::vector<std::string> lockstep_service(const std::string& name, const std::string& scenario,
                                                 double duration_s, std::uint32_t domain,
                                                 const std::vector<std::string>& extra) {
  std::vector<std::string> args = {binary_path("services/" + name + "/trustfly-" + name), "--scenario",
                                   source_path(scenario), "--domain", std::to_string(domain),
                                   "--duration", std::to_string(duration_s), "--mode", "lockstep"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

}  // namespace tf::testing
