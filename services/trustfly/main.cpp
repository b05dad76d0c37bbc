// trustfly: one command line for the whole stack. Services are their own executables;
// this tool runs experiments and inspects the topic contract.
#include "commands.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/version.hpp"
#include "tf/service/cli_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"trustfly: a DDS-based distributed flight stack for quadrotors", "trustfly"};
  app.set_version_flag("--version", std::string(tf::core::version_string()));
  app.require_subcommand(1);
  tf::cli::GlobalOptions global;
  app.add_option("--log-level", global.log_level, "log level: " + tf::core::log_level_names())
      ->capture_default_str();

  tf::cli::Action action;
  tf::cli::register_topics(app, action);
  tf::cli::register_sim(app, global, action);
  tf::cli::register_log(app, action);
  tf::cli::register_replay(app, action);
  tf::cli::register_up(app, global, action);
  tf::cli::register_status(app, global, action);
  tf::cli::register_report(app, action);
  tf::cli::register_analyze(app, action);
  tf::cli::register_model(app, action);
  tf::cli::register_dataset(app, action);
  tf::cli::register_reproduce(app, action);
  tf::cli::register_view(app, action);

  return tf::service::run_cli(app, argc, argv, action,
                              [&] { tf::core::init_logging("trustfly", global.log_level); });
}
