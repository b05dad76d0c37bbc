#include "tf/esn/reservoir_config.hpp"

#include <string>

#include "validation.hpp"

namespace tf::esn {

using detail::require_int;
using detail::require_open_closed;

void ReservoirConfig::validate() const {
  require_int("reservoir.input_count", input_count, 1, 10000);
  require_int("reservoir.units_per_layer", units_per_layer, 1, 10000);
  require_int("reservoir.layer_count", layer_count, 1, 1000);
  require_int("reservoir.layer_count * reservoir.units_per_layer",
              static_cast<std::int64_t>(layer_count) * units_per_layer, 1, 100000);
  require_open_closed("reservoir.input_scaling", input_scaling, 0.0, 1e6);
  require_open_closed("reservoir.inter_layer_scaling", inter_layer_scaling, 0.0, 1e6);
  require_open_closed("reservoir.spectral_radius", spectral_radius, 0.0, 100.0);
  // Table 5.1 writes alpha = 0 for "no leaky integration"; in the formula of (5.1a)
  // that is a = 1, and a = 0 would never move the state.
  require_open_closed("reservoir.leak_rate (1 = no leaky integration, Table 5.1)", leak_rate, 0.0, 1.0);
  require_int("reservoir.washout_steps", washout_steps, 0, 1000000000);

  const auto check_vector = [this](const Eigen::VectorXd& v, const std::string& name, bool positive) {
    if (v.size() == 0) {
      return;
    }
    if (v.size() != input_count) {
      detail::fail_range(name + ".size()", "0 (identity) or input_count = " + std::to_string(input_count),
                         v.size());
    }
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      const std::string field = name + "[" + std::to_string(i) + "]";
      if (positive) {
        require_open_closed(field, v(i), 0.0, 1e12);
      } else {
        detail::require_closed(field, v(i), -1e12, 1e12);
      }
    }
  };
  check_vector(input_offset, "reservoir.input_offset", false);
  check_vector(input_scale, "reservoir.input_scale", true);
}

}  // namespace tf::esn
