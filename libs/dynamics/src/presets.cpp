#include "tf/dynamics/presets.hpp"

#include <cmath>

namespace tf::dynamics::presets {

VehicleParams airsim_quad() {
  VehicleParams v;
  v.mass_kg = 1.5;
  v.inertia_kgm2 = Eigen::Vector3d(1.469e-2, 1.686e-2, 3.093e-2).asDiagonal();
  v.gravity_mps2 = 9.81;
  v.moment_arm_m = 0.345;  // prop spacing 2 l = 0.690 m
  // C_T = 0.1099, C_P = 0.04016, rho = 1.225 kg/m^3, D = 0.2286 m (AirSim convention).
  v.rotor.thrust_coefficient_N_per_radps2 = 9.312771532e-6;
  v.rotor.torque_coefficient_Nm_per_radps2 = 1.238144458e-7;
  v.rotor.prop_radius_m = 0.1143;
  v.rotor.min_speed_radps = 0.0;
  v.rotor.max_speed_radps = 890.0;
  v.rotor.time_constant_up_s = 0.005;
  v.rotor.time_constant_down_s = 0.005;
  v.drag.rotor_drag_coefficient_N_per_mps_per_radps = 1.6e-4;
  v.drag.body_drag_coefficients_N_per_mps2 = Eigen::Vector3d(0.016, 0.016, 0.04);
  v.drag.angular_drag_coefficient_Nm_per_radps = 2.0e-3;
  return v;
}

VehicleParams parrot_mini() {
  VehicleParams v;
  v.mass_kg = 0.063;
  v.inertia_kgm2 = (1e-4 * Eigen::Vector3d(0.5829, 0.7169, 1.0)).asDiagonal();
  v.gravity_mps2 = 9.8;
  v.moment_arm_m = 0.04412346;  // d sqrt(2)/2 with d = 0.0624 m centre to rotor
  // Helicopter convention C_t = 0.0107, C_q = C_t sqrt(C_t / 2), rho = 1.184, R = 0.033 m.
  v.rotor.thrust_coefficient_N_per_radps2 = 4.719990367e-8;
  v.rotor.torque_coefficient_Nm_per_radps2 = 1.139283856e-10;
  v.rotor.prop_radius_m = 0.033;
  v.rotor.min_speed_radps = 372.0322567;  // sqrt(13840.8 * 10)
  v.rotor.max_speed_radps = 2630.665315;  // sqrt(13840.8 * 500)
  v.rotor.time_constant_up_s = 0.02;
  v.rotor.time_constant_down_s = 0.03;
  return v;  // drag zero, as in the Simulink model (Cdx = Cdy = 0)
}

VehicleParams thesis_ch5() {
  VehicleParams v;
  v.mass_kg = 2.95;
  v.inertia_kgm2 = Eigen::Vector3d(0.5, 0.5, 0.5).asDiagonal();
  v.gravity_mps2 = 9.81;
  v.moment_arm_m = 0.2;
  v.rotor.thrust_coefficient_N_per_radps2 = 1.447e-5;  // hover at 707.1 rad/s
  v.rotor.torque_coefficient_Nm_per_radps2 = 2.3e-7;   // c_Q / c_T = 0.016 m
  v.rotor.prop_radius_m = 0.165;
  v.rotor.min_speed_radps = 0.0;
  // Never binds in Ch. 5 (f_u, tau_u applied directly): hover at 8 % of max thrust.
  v.rotor.max_speed_radps = 2500.0;
  v.rotor.time_constant_up_s = 0.0;  // Ch. 5 applies f_u, tau_u directly
  v.rotor.time_constant_down_s = 0.0;
  return v;  // drag zero: Ch. 5 lumps all aerodynamics into f_a, tau_a
}

}  // namespace tf::dynamics::presets
