#include "tf/esn/readout_config.hpp"

#include "validation.hpp"

namespace tf::esn {

using detail::require_int;

void ReadoutConfig::validate() const {
  params::check_fields<ReadoutConfig>(*this, kReadoutFields, "readout.");
  require_int("readout.min_train_samples (0 = window_samples)", min_train_samples, 0, window_samples);
  const int form_value = static_cast<int>(form);
  require_int("readout.form (0 auto, 1 primal, 2 dual)", form_value, 0, 2);
}

}  // namespace tf::esn
