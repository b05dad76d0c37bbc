#pragma once
// Running a shell command line from a test and capturing what it prints.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace tf::testing {

struct CommandResult {
  int exit_code = -1;  ///< 128 + signal for a signal; -1 if the shell could not start
  std::string output;  ///< stdout (add "2>&1" to the command for stderr too)
};

/// Runs `command` with /bin/sh (popen), reading its stdout to the end.
inline CommandResult run_shell(const std::string& command) {
  CommandResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

}  // namespace tf::testing
