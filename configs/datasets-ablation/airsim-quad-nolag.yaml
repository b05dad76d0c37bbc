# Ablation only (docs/pinn.md, "Why the learned models stalled"): the AirSim quad of
# configs/vehicles/airsim-quad.yaml with an instantaneous motor (no lag), everything else
# identical. Not a vehicle to fly: it tests whether the motor lag limits the learned models.
name: airsim-quad-nolag

mass_kg: 1.5                      # Table 3.1
inertia_kgm2:                     # Table 3.1, body FRD, principal axes
  - [1.469e-2, 0.0, 0.0]
  - [0.0, 1.686e-2, 0.0]
  - [0.0, 0.0, 3.093e-2]
gravity_mps2: 9.81                # AirSim default
moment_arm_m: 0.345               # Table 3.1: propeller spacing 2 l = 0.690 m (Conyers L = 690 mm)

rotor:
  # Table 3.1 C_T = 1.099e-1, C_P = 4.016e-2 (AirSim convention, n in rev/s:
  # T = C_T rho n^2 D^4, Q = C_P rho n^2 D^5 / (2 pi)), rho = 1.225 kg/m^3 (AirSim
  # sea level), D = 0.2286 m, converted by
  # tf::dynamics::rotor_coefficients_from_propeller_convention():
  #   c_T = C_T rho D^4 / (4 pi^2), c_Q = C_P rho D^5 / (8 pi^3).
  thrust_coefficient_N_per_radps2: 9.312771532e-6
  torque_coefficient_Nm_per_radps2: 1.238144458e-7
  prop_radius_m: 0.1143           # Table 3.1: D = 0.2286 m
  min_speed_radps: 0.0
  # Choice: AirSim's default max_rpm 6396.667 (669.9 rad/s) would put hover of the
  # 1.5 kg vehicle at 94 % speed / 88 % thrust, leaving almost no control authority.
  # 890 rad/s (8499 rpm) puts hover (628.5 rad/s) at 50 % of the maximum thrust.
  max_speed_radps: 890.0
  # Ablation: no first-order lag (AirSim's control_signal_filter_tc is 0.005 s).
  time_constant_up_s: 0.0
  time_constant_down_s: 0.0

drag:
  # Choice (AirSim's drag is a per-face quadratic model without a published lumped
  # value): 0.4 N/(m/s) of horizontal rotor drag at hover, k = 0.4 / (4 * 628.5).
  rotor_drag_coefficient_N_per_mps_per_radps: 1.6e-4
  # Choice: k = 1/2 rho C_D A with C_D = 1.3 (AirSim's flat-plate value), frontal area
  # 0.02 m^2 (x, y) and plan area 0.05 m^2 (z).
  body_drag_coefficients_N_per_mps2: [0.016, 0.016, 0.04]
  # Choice: weak rotational damping (roll time constant J_xx / k ~ 7 s).
  angular_drag_coefficient_Nm_per_radps: 2.0e-3

# Operating limits (choices, not in the thesis): the defaults of every scenario that
# flies this airframe; a scenario's own reference_envelope overrides any of them.
# External setpoints outside this envelope are refused (docs/scenarios.md).
reference_envelope:
  speed_max_mps: 5.0
  acceleration_max_mps2: 8.0             # ~0.8 g: tilt about 40 deg at full acceleration
  jerk_max_mps3: 60.0
  snap_max_mps4: 600.0
  yaw_rate_max_radps: 3.0
  yaw_acceleration_max_radps2: 30.0
  tilt_max_rad: 0.8                      # 46 deg
  angular_rate_max_radps: 6.0
  angular_acceleration_max_radps2: 60.0
  thrust_max_N: 29.0                     # 4 c_T w_max^2 = 29.5 N (2 x the weight)
crash:
  touchdown_speed_max_mps: 2.0           # faster ground contact breaks legs or props
  ground_tilt_max_rad: 0.8               # touching down tilted more than this tips over
