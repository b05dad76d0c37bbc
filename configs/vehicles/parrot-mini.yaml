# Parrot Mambo mini-drone of thesis Ch. 4 (MathWorks Simulink quadcopter project).
# Keys and ranges: configs/vehicles/README.md.
# C++ twin: tf::dynamics::presets::parrot_mini() (keep both identical).
name: parrot-mini

mass_kg: 0.063                    # thesis 4.6.1 (= Simulink vehicleVars, model 'Mambo')
inertia_kgm2:                     # thesis 4.6.1: J = 1e-4 diag(0.5829, 0.7169, 1) kg m^2
  - [0.5829e-4, 0.0, 0.0]
  - [0.0, 0.7169e-4, 0.0]
  - [0.0, 0.0, 1.0e-4]
gravity_mps2: 9.8                 # thesis 4.6.1
# Simulink vehicleVars: Airframe.d = 0.0624 m centre to rotor; l = d sqrt(2)/2.
moment_arm_m: 0.04412346

rotor:
  # The thesis gives no rotor data; values from the Simulink model (vehicleVars.m):
  # helicopter convention T = C_t rho A (omega R)^2, Q = C_q rho A (omega R)^2 R with
  # C_t = 0.0107, C_q = C_t sqrt(C_t / 2) = 7.826e-4, rho = 1.184 kg/m^3, R = 0.033 m,
  # converted by tf::dynamics::rotor_coefficients_from_helicopter_convention().
  thrust_coefficient_N_per_radps2: 4.719990367e-8
  torque_coefficient_Nm_per_radps2: 1.139283856e-10
  prop_radius_m: 0.033
  # Simulink: omega^2 = 13840.8 * command, command in [10, 500].
  min_speed_radps: 372.0322567    # sqrt(13840.8 * 10)
  max_speed_radps: 2630.665315    # sqrt(13840.8 * 500); hover 1808 rad/s (47 % thrust)
  # Choice (the Simulink rotor dynamics are not a first-order lag with published
  # constants): small coreless motors, faster up than down (no active braking).
  time_constant_up_s: 0.02
  time_constant_down_s: 0.03

drag:
  # Simulink vehicleVars: Airframe.Cdx = Cdy = 0; no drag.
  rotor_drag_coefficient_N_per_mps_per_radps: 0.0
  body_drag_coefficients_N_per_mps2: [0.0, 0.0, 0.0]
  angular_drag_coefficient_Nm_per_radps: 0.0
