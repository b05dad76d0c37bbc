// `trustfly view --domain N [viewer options]`: a live view of a set that is already
// running. Runs trustfly-viewer (services/viewer) in this process's place, so the two are
// one program with one set of options (`trustfly view --help` lists them).
#include <cstdio>

#include "commands.hpp"
#include "exec_program.hpp"
#include "tf/deploy/executables.hpp"

namespace tf::cli {

void register_view(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("view",
                                 "watch (and with --allow-publish steer) a running set in Foxglove or a browser: "
                                 "runs trustfly-viewer with these arguments (docs/viewer.md)");
  cmd->allow_extras();
  cmd->prefix_command();  // everything after `view` belongs to trustfly-viewer, --help too
  cmd->set_help_flag();
  cmd->callback([cmd, &action] {
    const std::vector<std::string> args = cmd->remaining();
    action = [args] {
      const auto self = self_executable();
      if (!self) return 127;
      std::filesystem::path viewer;
      try {
        viewer = deploy::find_executable(deploy::kViewerExecutable, *self);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "trustfly: error: %s\n", e.what());
        return 127;
      }
      return exec_program(viewer, args);
    };
  });
}

}  // namespace tf::cli
