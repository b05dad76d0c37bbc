#include "tf/dynamics/vehicle_params.hpp"

#include <Eigen/Eigenvalues>
#include <numbers>
#include <string>

#include "validation.hpp"

namespace tf::dynamics {

using detail::require_open_closed;

void validate_inertia(const Eigen::Matrix3d& inertia_kgm2, const char* field) {
  const std::string name(field);
  if (!inertia_kgm2.allFinite()) {
    detail::fail_range(name, "a finite matrix", inertia_kgm2.norm());
  }
  const double scale = inertia_kgm2.norm();
  const double asymmetry = (inertia_kgm2 - inertia_kgm2.transpose()).norm();
  if (!(scale > 0.0) || asymmetry > 1e-9 * scale) {
    detail::fail_range(name + " (asymmetry |J - J^T|)", "a symmetric matrix (|J - J^T| <= 1e-9 |J|)",
                       asymmetry);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia_kgm2);
  const Eigen::Vector3d moments = eig.eigenvalues();  // ascending
  if (!(moments(0) > 0.0) || moments(2) > 1e6) {
    detail::fail_range(name + " (smallest principal moment)", "positive definite, moments in (0, 1e6] kg m^2",
                       moments(0));
  }
  // A rigid body's principal moments obey I_max <= I_a + I_b (equality for a flat plate).
  if (moments(2) > (moments(0) + moments(1)) * (1.0 + 1e-9)) {
    detail::fail_range(name + " (largest principal moment)",
                       "at most the sum of the other two (triangle inequality)", moments(2));
  }
}

void VehicleParams::validate() const {
  params::check_fields<VehicleParams>(*this, kVehicleFields);
  validate_inertia(inertia_kgm2, "inertia_kgm2");
  params::check_fields<RotorParams>(rotor, kRotorFields, "rotor.");
  require_open_closed("rotor.max_speed_radps", rotor.max_speed_radps, rotor.min_speed_radps, 1e5);
  params::check_fields<DragParams>(drag, kDragFields, "drag.");
}

RotorCoefficients rotor_coefficients_from_propeller_convention(double thrust_coefficient_C_T,
                                                               double power_coefficient_C_P,
                                                               double air_density_kgpm3,
                                                               double prop_diameter_m) {
  require_open_closed("thrust_coefficient_C_T", thrust_coefficient_C_T, 0.0, 10.0);
  require_open_closed("power_coefficient_C_P", power_coefficient_C_P, 0.0, 10.0);
  require_open_closed("air_density_kgpm3", air_density_kgpm3, 0.0, 100.0);
  require_open_closed("prop_diameter_m", prop_diameter_m, 0.0, 10.0);
  constexpr double pi = std::numbers::pi;
  const double D2 = prop_diameter_m * prop_diameter_m;
  const double D4 = D2 * D2;
  // n [rev/s] = omega / (2 pi), so n^2 = omega^2 / (4 pi^2); Q carries an extra 1/(2 pi).
  return {thrust_coefficient_C_T * air_density_kgpm3 * D4 / (4.0 * pi * pi),
          power_coefficient_C_P * air_density_kgpm3 * D4 * prop_diameter_m / (8.0 * pi * pi * pi)};
}

RotorCoefficients rotor_coefficients_from_helicopter_convention(double thrust_coefficient_C_t,
                                                                double torque_coefficient_C_q,
                                                                double air_density_kgpm3,
                                                                double prop_radius_m) {
  require_open_closed("thrust_coefficient_C_t", thrust_coefficient_C_t, 0.0, 10.0);
  require_open_closed("torque_coefficient_C_q", torque_coefficient_C_q, 0.0, 10.0);
  require_open_closed("air_density_kgpm3", air_density_kgpm3, 0.0, 100.0);
  require_open_closed("prop_radius_m", prop_radius_m, 0.0, 5.0);
  const double R2 = prop_radius_m * prop_radius_m;
  const double rho_A_R2 = air_density_kgpm3 * std::numbers::pi * R2 * R2;  // rho * (pi R^2) * R^2
  return {thrust_coefficient_C_t * rho_A_R2, torque_coefficient_C_q * rho_A_R2 * prop_radius_m};
}

}  // namespace tf::dynamics
