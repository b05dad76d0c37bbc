#pragma once
// `trustfly model train`: options shared by every model kind; each kind lives in its
// own model_train_<kind>.cpp (fnn and esn: the offline baselines of thesis 5.6.4).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tf::cli {

struct ModelTrainOptions {
  std::string kind;           ///< fnn | esn-offline
  /// MCAPs with trustfly/state/measured and trustfly/actuator/command; several: a mix of
  /// flights, each cut to the same training span, trained on together.
  std::vector<std::string> log_paths;
  /// Logs the model is only evaluated on (prediction RMS per span, open loop over their
  /// states), e.g. the closed-loop flight of an earlier model.
  std::vector<std::string> evaluate_log_paths;
  std::string out_path;       ///< model file to write
  std::string scenario_path;  ///< the scenario the log was flown with: vehicle (m, J, mixer) and T_s
  double train_from_s = 0.0;
  double train_until_s = 28.0;  ///< thesis 5.6.4: "data from 0-28 sec as training data"
  std::uint64_t seed = 1;       ///< split and initial weights
  int max_epochs = 1000;
  int max_fail = 6;
  int threads = 1;
  std::string step_solver = "exact";  ///< exact | cg (fnn::TrainingOptions::StepSolver)
  double initial_mu = 1e-3;
  bool verbose = false;
  /// esn-offline: lambda_r of the one ridge solve (default: the scenario's controllers.esn).
  std::optional<double> ridge_lambda;
};

int train_fnn(const ModelTrainOptions& options);
int train_esn_offline(const ModelTrainOptions& options);

}  // namespace tf::cli
