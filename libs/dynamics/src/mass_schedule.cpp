#include "tf/dynamics/mass_schedule.hpp"

#include <string>

#include "tf/dynamics/vehicle_params.hpp"
#include "validation.hpp"

namespace tf::dynamics {

void validate_mass_schedule(const MassPropertiesSchedule& schedule) {
  double previous_time_s = 0.0;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const MassPropertiesChange& change = schedule[i];
    const std::string prefix = "mass_schedule[" + std::to_string(i) + "].";
    detail::require_closed(prefix + "time_s", change.time_s, previous_time_s, 1e9);
    previous_time_s = change.time_s;
    if (!change.mass_kg && !change.inertia_kgm2) {
      detail::fail_range(prefix + "mass_kg/inertia_kgm2", "at least one of the two set", 0.0);
    }
    if (change.mass_kg) detail::require_open_closed(prefix + "mass_kg", *change.mass_kg, 0.0, 1000.0);
    if (change.inertia_kgm2) validate_inertia(*change.inertia_kgm2, (prefix + "inertia_kgm2").c_str());
  }
}

MassPropertiesSchedule thesis_ch4_helix_mass_schedule() {
  MassPropertiesChange inertia_change;
  inertia_change.time_s = 10.0;
  inertia_change.inertia_kgm2 = Eigen::Vector3d(0.0030, 0.0037, 0.0051).asDiagonal();
  MassPropertiesChange mass_change;
  mass_change.time_s = 20.0;
  mass_change.mass_kg = 0.093;
  return {inertia_change, mass_change};
}

}  // namespace tf::dynamics
