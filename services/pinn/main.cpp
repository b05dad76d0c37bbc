// trustfly-pinn: the commands of thesis Ch. 3 that train networks on libtorch, in their
// own executable so the `trustfly` command line does not link (and start) libtorch.
// `trustfly model train --kind dnn|pinn ...` and `trustfly reproduce ...` exec this
// binary, found beside `trustfly`, with the same arguments.
#include "pinn_commands.hpp"
#include "tf/core/version.hpp"
#include "tf/service/cli_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"trustfly-pinn: thesis Ch. 3 DNN/PINN training and Table 3.3 (run by `trustfly model train --kind "
               "dnn|pinn` and `trustfly reproduce`)",
               "trustfly-pinn"};
  app.set_version_flag("--version", std::string(tf::core::version_string()));
  app.require_subcommand(1);
  tf::cli::Action action;
  tf::cli::register_model_train(app, action);
  tf::cli::register_reproduce(app, action);
  return tf::service::run_cli(app, argc, argv, action);
}
