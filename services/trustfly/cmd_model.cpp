// `trustfly model train --kind KIND --log FILE.mcap --out MODEL ...`: learns a
// residual-force model offline from a recorded flight. A thin dispatcher: each kind's
// code is in model_train_<kind>.cpp.
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "model_train.hpp"

namespace tf::cli {

void register_model(CLI::App& app, Action& action) {
  auto* model = app.add_subcommand("model", "offline residual models learned from recorded flights");
  model->require_subcommand(1);
  auto o = std::make_shared<ModelTrainOptions>();
  auto* train = model->add_subcommand("train", "train a residual-force model from a log and write the model file");
  train->add_option("--kind", o->kind, "model kind: fnn (the thesis's 5.6.4 cascade-forward network)")
      ->required()
      ->check(CLI::IsMember({"fnn"}));
  train->add_option("--log", o->log_path, "MCAP recording (trustfly-logger, trustfly sim --out)")
      ->required()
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
  train->callback([&action, o] {
    action = [o] {
      if (o->kind == "fnn") return train_fnn(*o);
      throw std::invalid_argument("--kind: unknown model kind '" + o->kind + "'");
    };
  });
}

}  // namespace tf::cli
