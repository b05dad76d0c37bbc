#pragma once
// Running another of our executables in this process's place (`trustfly view` runs
// trustfly-viewer, the torch commands run trustfly-pinn), so each pair is one program with
// one set of options and one exit code.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tf::cli {

/// This process's executable (/proc/self/exe); prints why and returns nothing on failure.
std::optional<std::filesystem::path> self_executable();

/// Replaces this process with `program args...`. Returns only on failure, after printing
/// why: exit code 127, as a shell does for a command it cannot run.
int exec_program(const std::filesystem::path& program, const std::vector<std::string>& args);

}  // namespace tf::cli
