#pragma once
// Each `trustfly` subcommand lives in its own cmd_*.cpp and registers itself here.
// A registered command sets `run` to the action to perform after parsing.
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace tf::cli {

struct GlobalOptions {
  std::string log_level = "info";
};

/// The action chosen on the command line; returns the process exit code.
using Action = std::function<int()>;

void register_topics(CLI::App& app, Action& action);
void register_sim(CLI::App& app, const GlobalOptions& global, Action& action);
/// `trustfly log info|recover` (cmd_log.cpp).
void register_log(CLI::App& app, Action& action);
/// `trustfly replay FILE` (cmd_replay.cpp).
void register_replay(CLI::App& app, Action& action);
void register_up(CLI::App& app, const GlobalOptions& global, Action& action);
/// `trustfly model train` (cmd_model.cpp).
void register_model(CLI::App& app, Action& action);
void register_status(CLI::App& app, const GlobalOptions& global, Action& action);
/// `trustfly report FILE --out DIR` (cmd_report.cpp).
void register_report(CLI::App& app, Action& action);
/// `trustfly analyze FILE --out DIR` (cmd_analyze.cpp).
void register_analyze(CLI::App& app, Action& action);
/// `trustfly dataset` (cmd_dataset.cpp): Ch. 3 data sets.
void register_dataset(CLI::App& app, Action& action);
/// `trustfly reproduce table-3.3` (cmd_reproduce.cpp).
void register_reproduce(CLI::App& app, Action& action);
/// `trustfly view` (cmd_view.cpp): runs trustfly-viewer, the live view.
void register_view(CLI::App& app, Action& action);

}  // namespace tf::cli
