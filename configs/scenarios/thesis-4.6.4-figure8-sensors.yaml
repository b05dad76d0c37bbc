# Thesis 4.6.4, maneuver #3, as the thesis flies it: the fast figure-8 of the Ch. 4
# Parrot mini-drone "in addition to the parametric uncertainties in m and J", with sensor
# noise that reaches the controllers and rotor dynamics. 4.6.4 gives neither the values
# nor the times of the m and J changes; we take the 4.6.3 values and spacing (J to
# diag(0.0030, 0.0037, 0.0051), then m to 0.093 kg 10 s later) once the figure-8 flies
# (25 / 35 s). Not at 10 / 20 s: there the 51x inertia would coincide with the unblended
# 5.6 m/s reference step, which the 51x vehicle cannot fly even with J known from t = 0
# (log-map with the true J: crash at 12.1 s; docs/estimation.md). thesis-4.6.4-figure8.yaml
# is the same maneuver with the nominal m, J and the thesis IMU on the measured state.
# Keys: docs/scenarios.md, docs/estimation.md.
name: thesis-4.6.4-figure8-sensors
description: >
  Hover at the start point [8, 0, -4] m, then from 10 s track [8 cos(0.35 t), 8 sin(0.7 t),
  -4] m, yaw 0 (t since 10 s). The reference starts at 5.6 m/s east (no blend, as in the
  thesis). The true inertia jumps to diag(0.0030, 0.0037, 0.0051) kg m^2 at 25 s and the
  true mass to 0.093 kg at 35 s, in the steady figure-8; the controllers fly on the
  estimator's state. The adaptive law (inertia identified from torque) stays bounded, the
  log-map law crashes after the inertia jump.
vehicle: parrot-mini          # m 0.063 kg, J 1e-4 diag(0.5829, 0.7169, 1), g 9.8, rotor lag on
seed: 1
seeds: 5
duration_s: 50                # 40 s of figure-8: 2.2 periods of the x motion (18 s each)
control_period_s: 0.005       # 200 Hz, the Simulink Parrot model's controller rate
physics_step_s: 0.001         # 1 kHz physics
initial_state:
  position_ned_m: [8, 0, -4]
sensors: none
# What the controllers fly on: the onboard error-state Kalman filter (docs/estimation.md)
# fed by an ICM-42688-class IMU at 1 kHz, an indoor motion-capture system (0.5 mm,
# 100 Hz, 10 ms late) and a magnetometer heading. (With the thesis's own accelerometer
# noise power, 20x the ICM-42688's, and biases of its size the adaptive law does not
# stay bounded on the estimate: docs/estimation.md.)
sensor_suite:
  imu: icm42688
  position: motion_capture
  yaw: magnetometer
state_source: estimated
# The filter starts aligned on the ground-truth pose to 1 mrad tilt and 2 mrad yaw (a
# motion-capture initialisation; the default 10 / 20 mrad is a GNSS start).
estimator:
  initial_tilt_std_rad: 0.001
  initial_yaw_std_rad: 0.002
  initial_position_std_m: 0.001
  initial_velocity_std_mps: 0.005
mass_schedule:
  - {time_s: 25, inertia_diag_kgm2: [0.0030, 0.0037, 0.0051]}   # thesis 4.6.3 value, ~51x nominal
  - {time_s: 35, mass_kg: 0.093}                                # thesis 4.6.3 value, +48 %
trajectory:
  - {type: hover, position_ned_m: [8, 0, -4]}
  - {type: figure8_ch4, start_s: 10}
controllers:
  default: adaptive
  # Gains (adaptive and logmap share them; logmap = adaptive with both laws off):
  # K_r = w_n^2 J, K_w = 2 (0.9) w_n J with w_n = 20 rad/s (200 Hz control and the
  # 20/30 ms rotor lag), K_p = K_v = 3 1/s; c = half of the (4.19) bound (the loader
  # checks it). Projection sets as the helix scenario (m in [0.04, 0.12] kg, J columns up
  # to 1.2 x [0.0030, 0.0037, 0.0051] kg m^2).
  adaptive:
    mass_bounds_kg: [0.04, 0.12]
    inertia_max_diag_kgm2: [0.0030, 0.0037, 0.0051]
    attitude_bandwidth_radps: 20
    position_gain_per_s: 3
    # With the 51x inertia jump the fixed gains of (4.17) lose the attitude loop's
    # damping; the documented deviation of thesis-4.6.3-helix.yaml (libs/control README,
    # "Scheduled attitude gains") schedules K_r, K_w with the inertia estimate.
    scale_attitude_gains_with_inertia_estimate: true
    # Deviation (libs/control README, "Inertia from torque"), as thesis-4.6.3-helix-sensors:
    # the error-driven (4.18) extension ran J_bar to its bound within 2 s of the reference
    # step and the flight diverged 2.5-3 s after the jump on every gamma_inertia tried.
    identify_inertia_from_torque: true
    inertia_identification_rate_per_s: 2
    inertia_identification_filter_radps: 10
    inertia_identification_excitation_radps2: 0.2
    inertia_identification_torque_lag_s: 0.025
    c_per_s: 0.03
    yaw_bandwidth_radps: 10
