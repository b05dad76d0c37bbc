#include "tf/service/cli_main.hpp"

#include <cstdio>
#include <exception>

namespace tf::service {

int run_cli(CLI::App& app, int argc, char** argv, const std::function<int()>& action,
            const std::function<void()>& prepare) {
  try {
    app.parse(argc, argv);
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
