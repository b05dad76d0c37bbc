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

# Operating limits (choices, not in the thesis): the defaults of every scenario that
# flies this airframe; a scenario's own reference_envelope overrides any of them.
# External setpoints outside this envelope are refused (docs/scenarios.md).
reference_envelope:
  speed_max_mps: 3.0
  acceleration_max_mps2: 6.0
  jerk_max_mps3: 60.0
  snap_max_mps4: 600.0
  yaw_rate_max_radps: 3.0
  yaw_acceleration_max_radps2: 30.0
  tilt_max_rad: 0.8                      # 46 deg
  angular_rate_max_radps: 8.0            # a light frame turns faster
  angular_acceleration_max_radps2: 100.0
  thrust_max_N: 1.3                      # 4 c_T w_max^2 = 1.31 N (2.1 x the weight)
crash:
  touchdown_speed_max_mps: 1.5           # a 63 g frame with plastic legs
  ground_tilt_max_rad: 0.8
