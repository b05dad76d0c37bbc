#include "tf/esn/reservoir_config.hpp"

#include <string>

#include "validation.hpp"

namespace tf::esn {

using detail::require_int;
using detail::require_open_closed;

void ReservoirConfig::validate() const {
  require_int("reservoir.input_count", input_count, 1, 10000);
  params::check_fields<ReservoirConfig>(*this, kReservoirFields, "reservoir.");
  require_int("reservoir.layer_count * reservoir.units_per_layer",
              static_cast<std::int64_t>(layer_count) * units_per_layer, 1, 100000);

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
