#pragma once
// Physical parameters of one quadrotor airframe (thesis (2.1) and (2.4)), SI units.
// One struct per concern, each with its declared fields (key, unit, range) below;
// VehicleParams::validate() checks every field and throws std::invalid_argument naming
// the field and the expected range.
//
// The YAML presets in configs/vehicles/ use exactly these names (see the README there);
// the C++ presets in presets.hpp repeat their values for tests and benchmarks.
#include <Eigen/Core>

#include "tf/params/fields.hpp"

namespace tf::dynamics {

/// One rotor + motor (all four are identical). Rotor order and spin directions are in
/// docs/conventions.md ("Rotors").
struct RotorParams {
  /// c_T in (2.4): thrust of one rotor = c_T * omega^2, N/(rad/s)^2.
  double thrust_coefficient_N_per_radps2 = 0.0;
  /// c_Q in (2.4): reaction torque of one rotor = c_Q * omega^2, N m/(rad/s)^2.
  double torque_coefficient_Nm_per_radps2 = 0.0;
  /// Propeller radius (used by ground-effect models, not by the plant itself), m.
  double prop_radius_m = 0.0;
  /// Rotor speed limits; commands are clamped to [min, max], rad/s.
  double min_speed_radps = 0.0;
  double max_speed_radps = 0.0;
  /// First-order motor lag omega' = (omega_cmd - omega) / tau, with tau_up while the
  /// rotor speeds up and tau_down while it slows down, s. 0 means no lag.
  double time_constant_up_s = 0.0;
  double time_constant_down_s = 0.0;
};

/// Aerodynamic drag, all acting on the air-relative velocity v - v_wind.
struct DragParams {
  /// Linear rotor (blade-flapping / induced) drag: each rotor adds
  /// -k * omega_i * (v_air_x, v_air_y, 0) in the body frame (the component in the rotor
  /// plane), N / ((m/s) (rad/s)).
  double rotor_drag_coefficient_N_per_mps_per_radps = 0.0;
  /// Quadratic body drag per body axis, k_i = 1/2 rho C_D,i A_i:
  /// f_body,i = -k_i |v_air_body| v_air_body,i, N/(m/s)^2.
  Eigen::Vector3d body_drag_coefficients_N_per_mps2 = Eigen::Vector3d::Zero();
  /// Linear rotational damping tau = -k w (body frame), N m/(rad/s).
  double angular_drag_coefficient_Nm_per_radps = 0.0;
};

struct VehicleParams {
  double mass_kg = 0.0;
  /// Inertia about the centre of mass in the body (FRD) frame, kg m^2. Symmetric
  /// positive definite, principal moments satisfy the triangle inequality.
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();
  /// l in (2.4): distance from each rotor axis to the body x and y axes (X frame). The
  /// centre-to-rotor distance is sqrt(2) l and adjacent rotors are 2 l apart.
  double moment_arm_m = 0.0;
  /// g in (2.1); gravity is +g e3 in NED. 0 is allowed (tests of the free rigid body).
  double gravity_mps2 = 9.81;
  RotorParams rotor;
  DragParams drag;

  /// Throws std::invalid_argument("<field>: expected <range>, got <value>").
  void validate() const;
};

/// The vehicle file's top-level numbers (inertia_kgm2 is a matrix: validate_inertia).
inline constexpr params::Field<VehicleParams> kVehicleFields[] = {
    {"mass_kg", "kg", &VehicleParams::mass_kg, params::open_closed(0.0, 1000.0), "nominal mass m", true},
    {"moment_arm_m", "m", &VehicleParams::moment_arm_m, params::open_closed(0.0, 10.0),
     "l in (2.4): rotor axis to the body x and y axes", true},
    {"gravity_mps2", "m/s^2", &VehicleParams::gravity_mps2, params::closed(0.0, 100.0), "g in (2.1)"},
};
/// rotor: {...}; max_speed_radps must also exceed min_speed_radps.
inline constexpr params::Field<RotorParams> kRotorFields[] = {
    {"thrust_coefficient_N_per_radps2", "N/(rad/s)^2", &RotorParams::thrust_coefficient_N_per_radps2,
     params::open_closed(0.0, 1.0), "c_T in (2.4)", true},
    {"torque_coefficient_Nm_per_radps2", "N m/(rad/s)^2", &RotorParams::torque_coefficient_Nm_per_radps2,
     params::open_closed(0.0, 1.0), "c_Q in (2.4)", true},
    {"prop_radius_m", "m", &RotorParams::prop_radius_m, params::open_closed(0.0, 5.0),
     "propeller radius (ground-effect models)", true},
    {"min_speed_radps", "rad/s", &RotorParams::min_speed_radps, params::closed(0.0, 1e5), "lowest rotor speed"},
    {"max_speed_radps", "rad/s", &RotorParams::max_speed_radps, params::open_closed(0.0, 1e5),
     "highest rotor speed (> min_speed_radps)", true},
    {"time_constant_up_s", "s", &RotorParams::time_constant_up_s, params::closed(0.0, 10.0),
     "motor lag while speeding up (0: none)"},
    {"time_constant_down_s", "s", &RotorParams::time_constant_down_s, params::closed(0.0, 10.0),
     "motor lag while slowing down (0: none)"},
};
/// drag: {...}
inline constexpr params::Field<DragParams> kDragFields[] = {
    {"rotor_drag_coefficient_N_per_mps_per_radps", "N/((m/s)(rad/s))",
     &DragParams::rotor_drag_coefficient_N_per_mps_per_radps, params::closed(0.0, 1.0),
     "linear rotor drag per rotor, in the rotor plane"},
    {"body_drag_coefficients_N_per_mps2", "N/(m/s)^2", &DragParams::body_drag_coefficients_N_per_mps2,
     params::closed(0.0, 1e3), "quadratic body drag per body axis"},
    {"angular_drag_coefficient_Nm_per_radps", "N m/(rad/s)", &DragParams::angular_drag_coefficient_Nm_per_radps,
     params::closed(0.0, 1e3), "linear rotational damping"},
};

/// Throws std::invalid_argument unless J is a physical inertia matrix (finite,
/// symmetric, positive definite, triangle inequality on the principal moments).
/// `field` names the offending parameter in the message.
void validate_inertia(const Eigen::Matrix3d& inertia_kgm2, const char* field);

/// Per-(rad/s)^2 rotor coefficients.
struct RotorCoefficients {
  double thrust_coefficient_N_per_radps2 = 0.0;
  double torque_coefficient_Nm_per_radps2 = 0.0;
};

/// AirSim / UIUC propeller convention with n in rev/s:
///   T = C_T rho n^2 D^4,  Q = C_P rho n^2 D^5 / (2 pi).
/// With n = omega / (2 pi): c_T = C_T rho D^4 / (4 pi^2), c_Q = C_P rho D^5 / (8 pi^3).
RotorCoefficients rotor_coefficients_from_propeller_convention(double thrust_coefficient_C_T,
                                                               double power_coefficient_C_P,
                                                               double air_density_kgpm3,
                                                               double prop_diameter_m);

/// Helicopter convention (MathWorks Parrot minidrone model) with omega in rad/s:
///   T = C_t rho A (omega R)^2,  Q = C_q rho A (omega R)^2 R,  A = pi R^2.
RotorCoefficients rotor_coefficients_from_helicopter_convention(double thrust_coefficient_C_t,
                                                                double torque_coefficient_C_q,
                                                                double air_density_kgpm3,
                                                                double prop_radius_m);

}  // namespace tf::dynamics
