#pragma once
// `trustfly model train --kind dnn|pinn ...` (thesis Ch. 3): `trustfly-pinn model train`
// (pinn_commands.hpp), which `trustfly model train` execs.
#include <string>
#include <vector>

namespace tf::cli {

/// Parses the options after `--kind dnn|pinn` (args in command-line order) and trains.
int run_model_train_torch(const std::string& kind, const std::vector<std::string>& args);

}  // namespace tf::cli
