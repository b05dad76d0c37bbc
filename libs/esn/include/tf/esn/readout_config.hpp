#pragma once
// Configuration of the sliding-window ridge readout (thesis (5.3), Algorithm 2).
#include <cstdint>

namespace tf::esn {

/// Which closed form of the ridge solution (5.3) to use.
enum class RidgeFormChoice {
  kAuto,    ///< dual when window_samples < feature_count, primal otherwise
  kPrimal,  ///< W^T = (X Om X^T + lambda I)^-1 X Om Y^T, system of size feature_count
  kDual,    ///< W^T = X D (D X^T X D + lambda I)^-1 D Y^T, system of size window_samples
};

struct ReadoutConfig {
  /// N_b, the circular buffer length (thesis 5.6.3: 20).
  int window_samples = 20;
  /// Retrain every step once the buffer holds at least this many samples. 0 means
  /// window_samples, i.e. train only once the buffer is full (Algorithm 2, line 28).
  int min_train_samples = 0;
  /// lambda_r in (5.3) (Table 5.1: 0.1). Every feature, the bias included, is penalised.
  double ridge_lambda = 0.1;
  /// beta in (0, 1]: the sample of age a (0 = newest) gets weight beta^a in the squared
  /// error. 1 = plain sliding window (the thesis).
  double forgetting_factor = 1.0;
  RidgeFormChoice form = RidgeFormChoice::kAuto;
  /// Primal form only: X Om X^T and Y Om X^T are updated by rank-one adds/removes; every
  /// this many pushes they are rebuilt from the window so rounding cannot accumulate.
  int primal_refresh_period = 64;
  /// Power / inverse-power iterations for the condition-number estimate; 0 disables it
  /// (the report then holds NaN).
  int condition_iterations = 8;

  /// window_samples if min_train_samples is 0.
  int effective_min_train_samples() const {
    return min_train_samples == 0 ? window_samples : min_train_samples;
  }

  /// Throws std::invalid_argument("<field>: expected <range>, got <value>").
  void validate() const;
};

}  // namespace tf::esn
