# Vehicle of thesis Ch. 5 (MATLAB simulation of scenarios A and B, Table 5.2).
# Keys and ranges: configs/vehicles/README.md.
# C++ twin: tf::dynamics::presets::thesis_ch5() (keep both identical).
name: thesis-ch5

mass_kg: 2.95                     # thesis 5.6.3
inertia_kgm2:                     # thesis 5.6.3: J = diag(0.5, 0.5, 0.5) kg m^2
  - [0.5, 0.0, 0.0]
  - [0.0, 0.5, 0.0]
  - [0.0, 0.0, 0.5]
gravity_mps2: 9.81                # not stated in Ch. 5; standard value
# Choice (not in the thesis): 0.283 m centre to rotor, a typical 3 kg frame.
moment_arm_m: 0.2

rotor:
  # Choice (not in the thesis): c_T = 1.447e-5 puts hover at 707.1 rad/s.
  thrust_coefficient_N_per_radps2: 1.447e-5
  torque_coefficient_Nm_per_radps2: 2.3e-7   # c_Q / c_T = 0.016 m, typical of 13-inch props
  prop_radius_m: 0.165                       # 13-inch propeller
  min_speed_radps: 0.0
  # Choice: Ch. 5 applies f_u and tau_u directly (no actuator limits), so the limit is
  # set where it does not bind in scenarios A/B: hover (707.1 rad/s) is at 8 % of the
  # maximum thrust 4 c_T w_max^2 = 362 N (12.5 m g); roll/pitch torque up to
  # 2 l c_T w_max^2 = 36 N m with two rotors at the limit (5.8 N m at constant hover
  # thrust, bounded by w >= 0). With 1000 rad/s (hover at 50 % thrust) the feedback
  # against scenario A's 2 N m torque and [5, 3, 0] N force saturated the rotors at 0
  # and 1000 rad/s in the first seconds and the vehicle lost metres of altitude, a z error
  # far above the thesis's.
  max_speed_radps: 2500.0
  # Ch. 5 applies f_u and tau_u directly (no actuator dynamics): no lag.
  time_constant_up_s: 0.0
  time_constant_down_s: 0.0

drag:
  # Ch. 5 lumps all aerodynamics into f_a, tau_a: no separate drag.
  rotor_drag_coefficient_N_per_mps_per_radps: 0.0
  body_drag_coefficients_N_per_mps2: [0.0, 0.0, 0.0]
  angular_drag_coefficient_Nm_per_radps: 0.0

# Operating limits (choices, not in the thesis): the defaults of every scenario that
# flies this airframe; a scenario's own reference_envelope overrides any of them.
# External setpoints outside this envelope are refused (docs/scenarios.md).
reference_envelope:
  speed_max_mps: 5.0
  acceleration_max_mps2: 8.0
  jerk_max_mps3: 60.0
  snap_max_mps4: 600.0
  yaw_rate_max_radps: 2.0
  yaw_acceleration_max_radps2: 20.0
  tilt_max_rad: 0.8
  angular_rate_max_radps: 5.0
  angular_acceleration_max_radps2: 40.0
  thrust_max_N: 60.0                     # 2 x the weight (the rotors could give 362 N)
crash:
  touchdown_speed_max_mps: 2.0
  ground_tilt_max_rad: 0.8
