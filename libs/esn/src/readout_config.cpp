#include "tf/esn/readout_config.hpp"

#include "validation.hpp"

namespace tf::esn {

using detail::require_int;
using detail::require_open_closed;

void ReadoutConfig::validate() const {
  require_int("readout.window_samples", window_samples, 1, 100000);
  require_int("readout.min_train_samples (0 = window_samples)", min_train_samples, 0, window_samples);
  require_open_closed("readout.ridge_lambda", ridge_lambda, 0.0, 1e12);
  require_open_closed("readout.forgetting_factor", forgetting_factor, 0.0, 1.0);
  const int form_value = static_cast<int>(form);
  require_int("readout.form (0 auto, 1 primal, 2 dual)", form_value, 0, 2);
  require_int("readout.primal_refresh_period", primal_refresh_period, 1, 1000000000);
  require_int("readout.condition_iterations", condition_iterations, 0, 10000);
}

}  // namespace tf::esn
