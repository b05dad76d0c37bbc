// `trustfly model train --kind KIND ...`: learns a model offline from recorded flights.
// A thin dispatcher: each kind parses the options after --kind itself, so
// `trustfly model train --kind pinn --help` shows that kind's options:
//   fnn        the thesis's 5.6.4 cascade-forward residual-force network (below, and
//              model_train_fnn.cpp)
//   esn-offline  the ESN's reservoir with a readout fitted once and frozen
//              (model_train_esn.cpp)
//   dnn, pinn  the Ch. 3 inverse-dynamics networks, trained in trustfly-pinn (the
//              executable that links libtorch, services/pinn), which this execs
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "model_train.hpp"
#include "pinn_exec.hpp"

namespace tf::cli {
namespace {

int run_model_train_fnn(const std::vector<std::string>& args) {
  CLI::App app{"trustfly model train --kind fnn: the thesis's 5.6.4 cascade-forward residual-force network, "
               "trained by Levenberg-Marquardt with early stopping",
               "trustfly model train --kind fnn"};
  auto o = std::make_shared<ModelTrainOptions>();
  o->kind = "fnn";
  CLI::App* train = &app;
  train->add_option("--log", o->log_paths, "MCAP recording (trustfly-logger, trustfly sim --out); repeat --log "
                 "to train on a mix of flights (each cut to the same span, all flown with --scenario)")
      ->required()
      ->check(CLI::ExistingFile);
  train->add_option("--evaluate-log", o->evaluate_log_paths,
                    "MCAP the model is not trained on, only evaluated on (prediction RMS vs labels per span); repeatable")
      ->check(CLI::ExistingFile);
  train->add_option("--out", o->out_path, "model file to write")->required();
  train->add_option("--scenario", o->scenario_path,
                    "scenario the log was flown with (its vehicle's nominal m, J and mixer, and T_s, make the labels)")
      ->required()
      ->check(CLI::ExistingFile);
  train->add_option("--train-from-s", o->train_from_s, "start of the training span, s")->capture_default_str();
  train->add_option("--train-until-s", o->train_until_s, "end of the training span (exclusive), s")
      ->capture_default_str();
  train->add_option("--seed", o->seed, "seed of the train/validation/test split and the initial weights")
      ->capture_default_str();
  train->add_option("--max-epochs", o->max_epochs, "Levenberg-Marquardt epochs at most")->capture_default_str();
  train->add_option("--max-fail", o->max_fail, "early stopping: epochs without validation improvement")
      ->capture_default_str();
  train->add_option("--threads", o->threads, "evaluation threads")->capture_default_str();
  train->add_option("--step-solver", o->step_solver,
                    "LM step: exact (Cholesky of the normal equations, as trainlm) or cg (inexact, conjugate gradients)")
      ->check(CLI::IsMember({"exact", "cg"}))
      ->capture_default_str();
  train->add_option("--initial-mu", o->initial_mu, "initial LM damping mu (trust region radius 1/mu)")
      ->capture_default_str();
  train->add_flag("--verbose", o->verbose, "print the solver's progress per iteration");
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses from the back
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return train_fnn(*o);
}

int run_model_train_esn_offline(const std::vector<std::string>& args) {
  CLI::App app{"trustfly model train --kind esn-offline: the scenario's ESN (controllers.esn) with its readout "
               "fitted once by ridge regression over [0, --train-until-s) of a log and frozen",
               "trustfly model train --kind esn-offline"};
  auto o = std::make_shared<ModelTrainOptions>();
  o->kind = "esn-offline";
  app.add_option("--log", o->log_paths, "MCAP recording (trustfly-logger, trustfly sim --out); repeat --log "
                 "to train on a mix of flights (each cut to the same span, all flown with --scenario)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--evaluate-log", o->evaluate_log_paths,
                 "MCAP the readout is not fitted on, only evaluated on (prediction RMS vs labels per span); repeatable")
      ->check(CLI::ExistingFile);
  app.add_option("--out", o->out_path, "readout file to write")->required();
  app.add_option("--scenario", o->scenario_path,
                 "scenario the log was flown with (its ESN, vehicle and T_s make the reservoir and the labels)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--train-from-s", o->train_from_s,
                 "start of the training span: must be 0 (the reservoir runs from the start of the log)")
      ->capture_default_str();
  app.add_option("--train-until-s", o->train_until_s, "end of the training span [0, t) (exclusive), s")
      ->capture_default_str();
  app.add_option("--seed", o->seed, "run seed whose reservoir is used (the online esn's of that seed)")
      ->capture_default_str();
  app.add_option("--ridge-lambda", o->ridge_lambda, "lambda_r of the ridge solve (default: controllers.esn's)")
      ->check(CLI::PositiveNumber);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses from the back
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return train_esn_offline(*o);
}

struct ModelOptions {
  std::string kind;
};

}  // namespace

void register_model(CLI::App& app, Action& action) {
  auto options = std::make_shared<ModelOptions>();
  auto* cmd = app.add_subcommand("model", "train data-driven models from recorded flights");
  cmd->require_subcommand(1);
  auto* train = cmd->add_subcommand("train", "train a model; the options after --kind depend on the kind "
                                             "(trustfly model train --kind fnn --help)");
  train->add_option("--kind", options->kind,
                    "fnn (thesis 5.6.4 residual-force network) | esn-offline (the ESN with a frozen readout) | dnn | "
                    "pinn (thesis Ch. 3 inverse dynamics)")
      ->required()
      ->check(CLI::IsMember({"fnn", "esn-offline", "dnn", "pinn"}));
  train->allow_extras();
  train->set_help_flag();  // --help goes to the kind's own parser
  train->callback([&action, options, train] {
    auto extras = train->remaining();
    action = [options, extras] {
      if (options->kind == "fnn") return run_model_train_fnn(extras);
      if (options->kind == "esn-offline") return run_model_train_esn_offline(extras);
      std::vector<std::string> args{"model", "train", "--kind", options->kind};
      args.insert(args.end(), extras.begin(), extras.end());
      return exec_pinn(args);
    };
  });
}

}  // namespace tf::cli
