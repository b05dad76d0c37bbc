# thesis-4.6.3-helix.yaml flown on the onboard estimator instead of the true state (the
# same inertia and mass jumps, gains and projection sets). Keys: docs/scenarios.md,
# docs/estimation.md.
name: thesis-4.6.3-helix-sensors
description: >
  Hover at [0, 0, -5] m, yaw 0, then from 10 s track [t, sin(pi t / 7), -4 - cos(pi t / 7)]
  m with yaw sin(0.3 t) (t since 10 s). The true inertia jumps to diag(0.0030, 0.0037,
  0.0051) kg m^2 at 10 s and the true mass to 0.093 kg at 20 s; the controllers keep the
  nominal model of the vehicle file as their start value (the adaptive one estimates).
vehicle: parrot-mini          # m 0.063 kg, J 1e-4 diag(0.5829, 0.7169, 1), g 9.8, rotor lag on
seed: 1
seeds: 1
duration_s: 40                # 30 s of helix: 30 m north, two periods of the ellipse
control_period_s: 0.002       # 500 Hz control
physics_step_s: 0.001         # 1 kHz physics
# Choice: the thesis takes off first; we start in hover at the helix's start point.
initial_state:
  position_ned_m: [0, 0, -5]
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
  - {time_s: 10, inertia_diag_kgm2: [0.0030, 0.0037, 0.0051]}   # thesis 4.6.3, ~51x nominal
  - {time_s: 20, mass_kg: 0.093}                                # thesis 4.6.3, +48 %
trajectory:
  - {type: hover, position_ned_m: [0, 0, -5]}
  # Choice: blend in over 3 s (C^4). The helix starts with velocity [1, pi/7, 0] m/s and yaw rate 0.3 rad/s; a step from hover tilts the drone by
  # 0.6 rad at once, just as the inertia jumps.
  - {type: helix_ch4, start_s: 10, blend_s: 3}
controllers:
  default: adaptive
  # Gains (adaptive and logmap share them; logmap = adaptive with both laws off):
  # K_r = w_n^2 J, K_w = 2 (0.9) w_n J of the NOMINAL J with w_n = 40 rad/s, K_p = K_v =
  # 3 1/s, c = half the (4.19) bound for J up to 0.0051 kg m^2 (checked by the loader).
  # With these keys alone (thesis law (4.17): K_r, K_w fixed, J_bar only in the
  # feed-forward) the attitude loop keeps w_n / sqrt(51) = 5.6 rad/s and damping 0.13
  # after the 51x inertia jump and every law diverges (MAE ~2 m). The thesis result
  # (adaptive bounded, log-map not) needs the deviation of libs/control README "Scheduled
  # attitude gains": K_r, K_w follow J_bar and (4.18) gets the matching regressor terms.
  # tests/sim/helix_adaptation_test.cpp flies the true-state helix with it (adaptive
  # bounded, log-map diverging); below, the same gains with the inertia identified from
  # torque for the noisy estimated state.
  adaptive:
    # Projection sets cover the jumps: m_bar in [0.04, 0.12] kg (true 0.063 -> 0.093),
    # column i of J_bar within a ball around the midpoint of [J_ii / 2, max_i] with
    # max = [0.0030, 0.0037, 0.0051] kg m^2 (for_vehicle; the thesis centres it at 0).
    mass_bounds_kg: [0.04, 0.12]
    inertia_max_diag_kgm2: [0.0030, 0.0037, 0.0051]
    attitude_bandwidth_radps: 40
    position_gain_per_s: 3
    # Deviation from (4.17), documented in libs/control/README.md: with fixed K_r, K_w
    # sized for the nominal J, the attitude loop loses its damping after the 51x inertia
    # jump and every law diverges. Scheduling K_r, K_w with the inertia estimate (and the
    # matching terms in (4.18)) lets the adaptive law track through the jump; logmap
    # (no adaptation, so fixed gains) still fails, as the thesis reports.
    scale_attitude_gains_with_inertia_estimate: true
    # Deviation (libs/control README, "Inertia from torque"): on the estimate the error-
    # driven (4.18) with the scheduled gains' extension ran J_bar to its 51x bound in the
    # first second of hover on every gamma_inertia tried (0.001-0.02), and 4 of 6 seeds
    # crashed after the jump. Identifying diag(J_bar) from the commanded torque (lagged by
    # the rotors' ~25 ms) and the filtered angular acceleration keeps J_bar at the truth in
    # hover and follows the jump within ~1 s (tests/sim/adaptive_estimate_test.cpp).
    identify_inertia_from_torque: true
    inertia_identification_rate_per_s: 2
    inertia_identification_filter_radps: 10
    inertia_identification_excitation_radps2: 0.2
    inertia_identification_torque_lag_s: 0.025
    c_per_s: 0.03                # (4.19) with the 10 rad/s yaw loop needs c < 0.041
    yaw_bandwidth_radps: 10      # the tiny yaw authority of the mini-drone saturates at 40 rad/s
