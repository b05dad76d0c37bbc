#include "tf/service/cli_main.hpp"

#include <cstdio>
#include <exception>
#include <string>

namespace tf::service {
namespace {

/// The deepest subcommand the command line chose (`app` itself when none).
const CLI::App* chosen(const CLI::App& app) {
  const auto parsed = app.get_subcommands();
  return parsed.empty() ? &app : chosen(*parsed.front());
}

/// "trustfly log" for the `log` subcommand of `trustfly`.
std::string command_path(const CLI::App& app) {
  const CLI::App* parent = app.get_parent();
  return parent == nullptr ? app.get_name() : command_path(*parent) + " " + app.get_name();
}

/// CLI11 answers a mistyped subcommand (`trustfly frobnicate`) with "A subcommand is
/// required", as if none had been given: name the word and the subcommands instead.
/// Returns false when the error was about something else.
bool explain_unknown_subcommand(const CLI::App& app) {
  const CLI::App* at = chosen(app);
  if (at->get_require_subcommand_min() == 0) return false;
  const std::vector<std::string> extra = at->remaining();
  if (extra.empty() || extra.front().empty() || extra.front()[0] == '-') return false;
  std::string names;
  for (const CLI::App* sub : at->get_subcommands([](const CLI::App*) { return true; }))
    names += (names.empty() ? "" : ", ") + sub->get_name();
  std::fprintf(stderr, "%s: unknown subcommand '%s'; expected one of: %s\nRun with --help for more information.\n",
               command_path(*at).c_str(), extra.front().c_str(), names.c_str());
  return true;
}

}  // namespace

int run_cli(CLI::App& app, int argc, char** argv, const std::function<int()>& action,
            const std::function<void()>& prepare) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::RequiredError& e) {
    if (explain_unknown_subcommand(app)) return e.get_exit_code();
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (prepare) prepare();
    return action ? action() : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "trustfly: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace tf::service
