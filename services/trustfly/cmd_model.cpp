// `trustfly model train --kind K ...`: a thin dispatcher over the model kind. Each kind
// parses its own options in its own file (dnn, pinn: model_train_torch.cpp).
#include <memory>

#include "commands.hpp"
#include "model_train_torch.hpp"

namespace tf::cli {
namespace {

struct ModelOptions {
  std::string kind;
};

}  // namespace

void register_model(CLI::App& app, Action& action) {
  auto options = std::make_shared<ModelOptions>();
  auto* cmd = app.add_subcommand("model", "train data-driven models of the quadrotor");
  cmd->require_subcommand(1);
  auto* train = cmd->add_subcommand("train", "train a model; the options after --kind depend on the kind "
                                             "(trustfly model train --kind pinn --help)");
  train->add_option("--kind", options->kind, "dnn | pinn (thesis Ch. 3)")->required()->check(CLI::IsMember({"dnn", "pinn"}));
  train->allow_extras();
  train->set_help_flag();  // --help goes to the kind's own parser
  train->callback([&action, options, train] {
    auto extras = train->remaining();
    action = [options, extras] { return run_model_train_torch(options->kind, extras); };
  });
}

}  // namespace tf::cli
