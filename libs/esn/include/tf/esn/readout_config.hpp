#pragma once
// Configuration of the sliding-window ridge readout (thesis (5.3), Algorithm 2).
#include <cstdint>

#include "tf/params/fields.hpp"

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

/// controllers.esn.readout: {...} (`form` is a name: auto, primal, dual).
/// validate() also checks min_train_samples <= window_samples.
inline constexpr params::Field<ReadoutConfig> kReadoutFields[] = {
    {"window_samples", "", &ReadoutConfig::window_samples, params::closed(1, 100000),
     "N_t, samples in the sliding window"},
    {"min_train_samples", "", &ReadoutConfig::min_train_samples, params::closed(0, 100000),
     "samples before the first fit (0 = window_samples)"},
    {"ridge_lambda", "", &ReadoutConfig::ridge_lambda, params::open_closed(0.0, 1e12), "ridge regularisation"},
    {"forgetting_factor", "", &ReadoutConfig::forgetting_factor, params::open_closed(0.0, 1.0),
     "weight beta^age of a sample (1 = plain sliding window, the thesis)"},
    {"primal_refresh_period", "", &ReadoutConfig::primal_refresh_period, params::closed(1, 1e9),
     "primal form: updates between full refactorisations"},
    {"condition_iterations", "", &ReadoutConfig::condition_iterations, params::closed(0, 10000),
     "power iterations of the condition estimate"},
};

}  // namespace tf::esn
