#pragma once
// The torch-linked commands of `trustfly-pinn` (thesis Ch. 3). `trustfly model train
// --kind dnn|pinn` and `trustfly reproduce` exec this executable with the same
// arguments, so `trustfly` itself does not link libtorch (services/trustfly/pinn_exec.cpp).
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace tf::cli {

/// The action chosen on the command line; returns the process exit code.
using Action = std::function<int()>;

/// `model train --kind dnn|pinn ...` (model_train_torch.cpp parses the options after --kind).
void register_model_train(CLI::App& app, Action& action);
/// `reproduce table-3.3 ...` (reproduce_table_3_3.cpp).
void register_reproduce(CLI::App& app, Action& action);

}  // namespace tf::cli
