#pragma once
// Mass and inertia that change at scheduled times (thesis 4.6.3: J is raised to
// diag(0.0030, 0.0037, 0.0051) kg m^2 at 10 s and m to 0.093 kg at 20 s, while the
// controller keeps its nominal values). A change only swaps the parameters: the body
// keeps its velocity and angular velocity (a payload that appears at rest relative to
// the body), matching the thesis' parameter step.
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace tf::dynamics {

struct MassPropertiesChange {
  /// Simulation time at which the new values take effect, s (>= 0).
  double time_s = 0.0;
  /// New mass, kg; unset keeps the current mass.
  std::optional<double> mass_kg;
  /// New inertia (body frame), kg m^2; unset keeps the current inertia.
  std::optional<Eigen::Matrix3d> inertia_kgm2;
};

/// Ordered by time (non-decreasing); changes at equal times apply in list order.
using MassPropertiesSchedule = std::vector<MassPropertiesChange>;

/// Throws std::invalid_argument naming the entry ("mass_schedule[i].<field>") if a time
/// is negative, not finite or out of order, if an entry sets nothing, or if a value is
/// not physical (mass in (0, 1000] kg, inertia as in validate_inertia()).
void validate_mass_schedule(const MassPropertiesSchedule& schedule);

/// The thesis 4.6.3 (elliptical helix) schedule for the Parrot mini-drone.
MassPropertiesSchedule thesis_ch4_helix_mass_schedule();

}  // namespace tf::dynamics
