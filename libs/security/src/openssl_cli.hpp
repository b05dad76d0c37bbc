#pragma once
// Runs Debian's `openssl` program (no shell: arguments are passed as they are).
#include <string>
#include <vector>

namespace tf::security::detail {

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs `openssl args...`, feeding `input` on its stdin. Throws std::runtime_error if the
/// program cannot be started (e.g. not installed: scripts/install-deps).
CommandResult run_openssl(const std::vector<std::string>& args, const std::string& input = {});

/// The same, throwing std::runtime_error with `what` and openssl's output on failure.
std::string openssl_or_throw(const std::vector<std::string>& args, const std::string& what,
                             const std::string& input = {});

}  // namespace tf::security::detail
