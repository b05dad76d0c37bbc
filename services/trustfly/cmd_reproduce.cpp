// `trustfly reproduce table-3.3 ...`: reproduces a thesis result on trustfly's own data.
// The work (training on libtorch) happens in trustfly-pinn; this command hands it every
// argument after `reproduce` unchanged (services/pinn/reproduce_table_3_3.cpp has the
// options; `trustfly reproduce --help` shows them).
#include "commands.hpp"
#include "pinn_exec.hpp"

namespace tf::cli {

void register_reproduce(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("reproduce", "reproduce a thesis result on trustfly's own data (table-3.3; "
                                              "runs trustfly-pinn)");
  cmd->prefix_command();   // everything after `reproduce` goes to trustfly-pinn as is
  cmd->set_help_flag();    // ... including --help
  cmd->callback([&action, cmd] {
    std::vector<std::string> args{"reproduce"};
    for (auto& a : cmd->remaining()) args.push_back(a);
    action = [args] { return exec_pinn(args); };
  });
}

}  // namespace tf::cli
