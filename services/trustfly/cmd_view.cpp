// `trustfly view --domain N [viewer options]`: a live view of a set that is already
// running. Runs trustfly-viewer (services/viewer) in this process's place, so the two are
// one program with one set of options (`trustfly view --help` lists them).
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "commands.hpp"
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
      std::error_code ec;
      const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
      if (ec) {
        std::fprintf(stderr, "trustfly: error: cannot find the trustfly executable (/proc/self/exe): %s\n",
                     ec.message().c_str());
        return 127;
      }
      std::filesystem::path viewer;
      try {
        viewer = deploy::find_executable(deploy::kViewerExecutable, self);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "trustfly: error: %s\n", e.what());
        return 127;
      }
      std::vector<std::string> storage{viewer.string()};
      storage.insert(storage.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (auto& s : storage) argv.push_back(s.data());
      argv.push_back(nullptr);
      std::fflush(nullptr);
      ::execv(argv[0], argv.data());
      std::fprintf(stderr, "trustfly: error: cannot run %s: %s\n", argv[0], std::strerror(errno));
      return 127;
    };
  });
}

}  // namespace tf::cli
