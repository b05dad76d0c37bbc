#pragma once
// The tail of every command-line executable's main() (`trustfly`, `trustfly-pinn`): parse,
// then run the action the chosen subcommand registered, turning errors into exit codes.
// CLI11 only (no DDS), so trustfly-pinn links it without the service runtime.
#include <functional>

#include <CLI/CLI.hpp>

namespace tf::service {

/// Parses argv into `app` and returns the exit code of `action` (0 when no subcommand set
/// one). `action` is read after parsing: the subcommands' callbacks assign it while
/// `app` parses. `prepare`, if given, runs between parsing and the action (e.g. logging
/// set-up from parsed options).
///  - a parse error, --help or --version: CLI11's message and exit code (app.exit);
///  - an exception from `prepare` or the action: "trustfly: error: <what>" on stderr, 1.
int run_cli(CLI::App& app, int argc, char** argv, const std::function<int()>& action,
            const std::function<void()>& prepare = {});

}  // namespace tf::service
